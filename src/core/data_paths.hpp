#pragma once
// Where ropewrap finds its data folders (robots/, scenarios/, config/) at run time: the
// ROPEWRAP_DATA_DIR environment variable when set, else the source tree the binary was built
// from. The project never reads ../shared at run time.

#include <filesystem>

namespace ropewrap {

//! Root folder holding robots/, scenarios/ and config/.
std::filesystem::path data_root();

//! data_root() / relative.
std::filesystem::path data_path(const std::filesystem::path& relative);

}  // namespace ropewrap
