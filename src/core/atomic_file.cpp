#include "core/atomic_file.hpp"

#include <fstream>
#include <system_error>

namespace ropewrap {
namespace fs = std::filesystem;

Status write_file_atomically(const fs::path& path, const std::string& contents) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec)
    return make_error(ErrorCode::kIoError,
                      "cannot create " + path.parent_path().string() + ": " + ec.message());
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << contents;
    out.flush();
    if (!out) return make_error(ErrorCode::kIoError, "cannot write " + tmp.string());
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return make_error(ErrorCode::kIoError,
                      "cannot rename " + tmp.string() + " to " + path.string());
  }
  return {};
}

Status write_folder_atomically(const fs::path& dir,
                               const std::function<Status(const fs::path&)>& fill) {
  std::error_code ec;
  const fs::path partial = dir.string() + ".partial";
  const fs::path old = dir.string() + ".old";
  fs::remove_all(partial, ec);
  fs::remove_all(old, ec);
  fs::create_directories(partial, ec);
  if (ec)
    return make_error(ErrorCode::kIoError,
                      "cannot create " + partial.string() + ": " + ec.message());
  if (Status s = fill(partial); !s) {
    fs::remove_all(partial, ec);
    return s;
  }
  if (fs::exists(dir)) {
    // Keep files of `dir` the callback did not produce (e.g. a truth.json beside a frame).
    for (const auto& entry : fs::directory_iterator(dir)) {
      const fs::path target = partial / entry.path().filename();
      if (!fs::exists(target)) fs::rename(entry.path(), target, ec);
    }
    fs::rename(dir, old, ec);
    if (ec) {
      fs::remove_all(partial, ec);
      return make_error(ErrorCode::kIoError, "cannot move aside " + dir.string());
    }
  }
  fs::rename(partial, dir, ec);
  if (ec)
    return make_error(ErrorCode::kIoError,
                      "cannot rename " + partial.string() + " to " + dir.string());
  fs::remove_all(old, ec);
  return {};
}

}  // namespace ropewrap
