// Errors thrown by xefg. Every error carries a message meant for the researcher: what went
// wrong, where (file, line, key, point) and, when known, the likely cause and a remedy.
// InputError is for bad user input (scenes, command line); NumericalError for a method that
// broke down (singular matrix, NaN, ill-conditioned moment matrix).
#pragma once

#include <stdexcept>
#include <string>

namespace xefg {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  using Error::Error;
};

class NumericalError : public Error {
 public:
  using Error::Error;
};

/// Checks a precondition that must hold in every build; throws Error with the message.
#define XEFG_REQUIRE(condition, message)                                             \
  do {                                                                               \
    if (!(condition)) throw ::xefg::Error(std::string(__func__) + ": " + (message)); \
  } while (false)

}  // namespace xefg
