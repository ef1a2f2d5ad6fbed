#pragma once
// RecordedCamera: replays a folder of frame folders (DESIGN §3.1), in name order — a session's
// frames, or a real camera's capture — so perception and the session run without a camera.

#include <filesystem>
#include <vector>

#include "robot/camera.hpp"

namespace ropewrap::robot {

class RecordedCamera final : public Camera {
 public:
  //! Errors: kFileNotFound (no such folder), kNotVisible (it holds no frame folder: none with
  //! a color.png).
  static Result<RecordedCamera> open(const std::filesystem::path& folder);

  //! The next frame folder's frame. Errors: kNotVisible after the last one; load_frame's.
  Result<RgbdFrame> capture() override;

  std::size_t size() const { return frames_.size(); }

 private:
  std::vector<std::filesystem::path> frames_;
  std::size_t next_{0};
};

}  // namespace ropewrap::robot
