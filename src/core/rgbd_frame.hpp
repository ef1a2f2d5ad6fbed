#pragma once
// RgbdFrame: one registered colour + depth capture and its on-disk form (DESIGN §3.1).
//
// On disk a frame is a folder with `color.png` (8-bit BGR), `depth.png` (16-bit, depth units,
// 0 = invalid, registered to colour) and `camera.yaml` (`width, height, fx, fy, cx, cy,
// depth_scale_m`, optional `T_world_camera` as 16 numbers, row-major). A simulator may add
// `truth.json` beside them; nothing in this file reads it. `load_frame` is what `perceive` and
// the recorded-frames camera use, and it works on frames saved from a real D415.

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/camera_model.hpp"
#include "core/pose.hpp"
#include "core/result.hpp"

namespace ropewrap {

struct RgbdFrame {
  cv::Mat color;                       //!< CV_8UC3, BGR, height x width
  cv::Mat depth;                       //!< CV_16UC1, depth units, 0 = invalid, height x width
  CameraIntrinsics intrinsics;         //!< shared by colour and depth
  double depth_scale_m{0.001};         //!< metres per depth unit
  std::optional<Pose> T_world_camera;  //!< extrinsics when known (optical frame in world)

  //! Depth at pixel (u, v) [m]; 0 where invalid. Precondition: inside the image.
  double depth_m(int u, int v) const;

  //! Checks image types, that both images match the intrinsics' size, the intrinsics, a
  //! depth scale in (0, 1] m and finite extrinsics; kInvalidArgument naming the mismatch.
  Status validate() const;
};

//! Reads a frame folder. Errors: kFileNotFound (folder or one of the three files missing),
//! kParseError (unreadable PNG or YAML, NaN or missing camera.yaml key, naming the key),
//! kInvalidArgument (validate() fails: wrong image type or size mismatch).
Result<RgbdFrame> load_frame(const std::filesystem::path& dir);

//! Writes color.png, depth.png and camera.yaml into the existing folder `dir` (not atomic;
//! for callers that assemble a larger folder atomically). Errors: kInvalidArgument, kIoError.
Status write_frame_files(const RgbdFrame& frame, const std::filesystem::path& dir);

//! Writes a frame folder atomically: the files go to `<dir>.partial` first, which then
//! replaces `dir`, so a reader never sees half a frame. Other files already in `dir` are
//! kept. Errors: kInvalidArgument (frame.validate()), kIoError.
Status save_frame(const RgbdFrame& frame, const std::filesystem::path& dir);

}  // namespace ropewrap
