#pragma once
// How every subcommand ends on an error (docs/errors.md): the brief on stderr, exit 2 for bad
// input (the user can fix it), 1 for run-time failures.

#include <iostream>

#include "core/result.hpp"

namespace ropewrap::app {

inline int report_failure(const Error& e) {
  std::cerr << "ropewrap: " << e.brief() << "\n";
  const bool bad_input = e.code == ErrorCode::kInvalidArgument ||
                         e.code == ErrorCode::kParseError || e.code == ErrorCode::kUnknownKey ||
                         e.code == ErrorCode::kMissingKey || e.code == ErrorCode::kFileNotFound ||
                         e.code == ErrorCode::kUnreachable || e.code == ErrorCode::kNotVisible;
  return bad_input ? 2 : 1;
}

}  // namespace ropewrap::app
