// Running a helper program (the chart script) with an argument vector, never through a shell:
// no argument is ever interpreted as shell syntax, so quotes, spaces and `;` in titles or
// paths reach the program as they are.
#pragma once

#include <string>
#include <vector>

namespace xefg {

/// Runs argv[0] (searched in PATH when it has no '/') with argv, waits, and returns its exit
/// status (128 + signal when killed, 127 when it could not be started).
int run_program(const std::vector<std::string>& argv);

}  // namespace xefg
