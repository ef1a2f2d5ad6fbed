#include "planning/spiral_path.hpp"

#include <cmath>

#include "core/units.hpp"

namespace ropewrap::planning {

double SpiralParams::rope_length_to_grasp_m() const { return 2 * kPi * radius_m + lprime_m; }

Pose spiral_pose_in_rod(const SpiralParams& p, double theta) {
  const double s = p.rope_length_to_grasp_m() - theta * p.radius_m;  // B′ to gripper
  const double c = std::cos(theta);
  const double sn = std::sin(theta);
  // eq. spiral in the cross-section frame (x2d front, y2d down), then z_rod = −y2d.
  const double x2d = p.radius_m * c - s * sn;
  const double y2d = p.radius_m * sn + s * c;
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x2d, p.axial_origin_m + p.advance_m * theta / (2 * kPi), -y2d);
  const Eigen::Vector3d x_axis(-sn, 0, -c);  // rope direction (−sin θ, cos θ) in 2-D
  const Eigen::Vector3d y_axis(0, 1, 0);
  T.linear().col(0) = x_axis;
  T.linear().col(1) = y_axis;
  T.linear().col(2) = x_axis.cross(y_axis);
  return T;
}

}  // namespace ropewrap::planning
