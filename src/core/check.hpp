#pragma once
// ROPEWRAP_CHECK: the third error tier (STYLE §8). A broken invariant — a programmer error,
// never bad input — prints file, line and message to stderr and aborts, in release builds too.

#include <string>

namespace ropewrap::detail {
[[noreturn]] void check_failed(const char* file,
                               int line,
                               const char* condition,
                               const std::string& message);
}  // namespace ropewrap::detail

#define ROPEWRAP_CHECK(condition, message)                                       \
  do {                                                                           \
    if (!(condition)) {                                                          \
      ::ropewrap::detail::check_failed(__FILE__, __LINE__, #condition, message); \
    }                                                                            \
  } while (false)
