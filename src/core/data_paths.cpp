#include "core/data_paths.hpp"

#include <cstdlib>

namespace ropewrap {

std::filesystem::path data_root() {
  if (const char* env = std::getenv("ROPEWRAP_DATA_DIR"); env && *env) return env;
  return ROPEWRAP_SOURCE_DIR;
}

std::filesystem::path data_path(const std::filesystem::path& relative) {
  return data_root() / relative;
}

}  // namespace ropewrap
