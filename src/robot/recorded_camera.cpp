#include "robot/recorded_camera.hpp"

#include <algorithm>

namespace ropewrap::robot {
namespace fs = std::filesystem;

Result<RecordedCamera> RecordedCamera::open(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    return make_error(ErrorCode::kFileNotFound,
                      "recorded frames: " + folder.string() + " is not a folder");
  }
  RecordedCamera cam;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "color.png"))
      cam.frames_.push_back(entry.path());
  }
  if (cam.frames_.empty()) {
    return make_error(
        ErrorCode::kNotVisible,
        "recorded frames: " + folder.string() + " holds no frame folder (a folder with color.png)");
  }
  std::sort(cam.frames_.begin(), cam.frames_.end());
  return cam;
}

Result<RgbdFrame> RecordedCamera::capture() {
  if (next_ >= frames_.size()) {
    return make_error(
        ErrorCode::kNotVisible,
        "recorded frames: all " + std::to_string(frames_.size()) + " frames were replayed");
  }
  return load_frame(frames_[next_++]);
}

}  // namespace ropewrap::robot
