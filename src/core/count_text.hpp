#pragma once
// A count and its noun, for messages and reports ("1 wrap", "3 wraps").

#include <cstddef>
#include <string>

namespace ropewrap {

//! `n` and `noun`, the noun plural unless n is 1 ("1 wrap", "3 wraps"); `noun` takes an "s".
std::string count_text(std::size_t n, const std::string& noun);

}  // namespace ropewrap
