// The source folder of the checkout the tests were built from (for scenes and data files).
// It is compiled into one object only (source_dir.cpp), so that every other test object is
// the same in any checkout and the compiler cache serves them.
#pragma once

namespace xefg::test {

/// The absolute path of the project's source folder.
const char* source_dir();

}  // namespace xefg::test
