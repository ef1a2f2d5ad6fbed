#pragma once
// Camera: what every RGB-D backend implements (the simulator's D415, recorded frames, a
// RealSense through ROS). The session asks for a frame when it needs one; frames carry their
// intrinsics and, when the backend knows it, T_world_camera.

#include "core/result.hpp"
#include "core/rgbd_frame.hpp"

namespace ropewrap::robot {

class Camera {
 public:
  virtual ~Camera() = default;
  //! The next frame. Errors: kRenderError / kIoError / kNotVisible (no frame to give), with
  //! the backend's reason.
  virtual Result<RgbdFrame> capture() = 0;
};

}  // namespace ropewrap::robot
