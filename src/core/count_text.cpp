#include "core/count_text.hpp"

namespace ropewrap {

std::string count_text(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace ropewrap
