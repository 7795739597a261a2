#include "tests/support/source_dir.hpp"

namespace xefg::test {

const char* source_dir() {
  return XEFG_SOURCE_DIR;
}

}  // namespace xefg::test
