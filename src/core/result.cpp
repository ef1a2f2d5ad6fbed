#include "core/result.hpp"

#include <cstdio>
#include <cstdlib>

namespace ropewrap {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid_argument";
    case ErrorCode::kParseError:
      return "parse_error";
    case ErrorCode::kUnknownKey:
      return "unknown_key";
    case ErrorCode::kMissingKey:
      return "missing_key";
    case ErrorCode::kFileNotFound:
      return "file_not_found";
    case ErrorCode::kIoError:
      return "io_error";
    case ErrorCode::kUnreachable:
      return "unreachable";
    case ErrorCode::kNotVisible:
      return "not_visible";
    case ErrorCode::kSimulationError:
      return "simulation_error";
    case ErrorCode::kRenderError:
      return "render_error";
    case ErrorCode::kRopeLost:
      return "rope_lost";
    case ErrorCode::kAmbiguous:
      return "ambiguous";
  }
  return "unknown_error";
}

namespace detail {
void check_failed(const char* file, int line, const char* condition, const std::string& message) {
  std::fprintf(
      stderr, "ROPEWRAP_CHECK failed at %s:%d: (%s) %s\n", file, line, condition, message.c_str());
  std::abort();
}
}  // namespace detail

}  // namespace ropewrap
