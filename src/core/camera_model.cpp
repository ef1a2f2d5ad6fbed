#include "core/camera_model.hpp"

#include <cmath>

namespace ropewrap {

CameraIntrinsics CameraIntrinsics::d415(int width, int height) {
  CameraIntrinsics c;
  c.width = width;
  c.height = height;
  // Square pixels and a centred principal point, as the MuJoCo renderer produces them.
  // The D415 colour FOV is fixed vertically (42.7°): fy scales with the height (920 px at 720
  // rows, 613.3 px at 480 rows, matching the units quoted in notes/perception-findings.md §6).
  const double f = 920.0 * static_cast<double>(height) / 720.0;
  c.fx = f;
  c.fy = f;
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

double CameraIntrinsics::fovy_rad() const { return 2.0 * std::atan(0.5 * height / fy); }

Eigen::Vector2d CameraIntrinsics::project(const Eigen::Vector3d& p) const {
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

Eigen::Vector3d CameraIntrinsics::unproject(double u, double v, double z) const {
  return {(u - cx) / fx * z, (v - cy) / fy * z, z};
}

Status CameraIntrinsics::validate() const {
  auto bad = [](const std::string& what) { return make_error(ErrorCode::kInvalidArgument, what); };
  if (width <= 0 || height <= 0) {
    return bad("camera size " + std::to_string(width) + "x" + std::to_string(height) +
               " must be positive");
  }
  if (!std::isfinite(fx) || !std::isfinite(fy) || fx <= 0 || fy <= 0) {
    return bad("camera focal lengths fx=" + std::to_string(fx) + ", fy=" + std::to_string(fy) +
               " must be finite and > 0");
  }
  if (!std::isfinite(cx) || !std::isfinite(cy) || cx < 0 || cy < 0 || cx > width || cy > height) {
    return bad("camera principal point (" + std::to_string(cx) + ", " + std::to_string(cy) +
               ") must be finite and inside the " + std::to_string(width) + "x" +
               std::to_string(height) + " image");
  }
  return {};
}

}  // namespace ropewrap
