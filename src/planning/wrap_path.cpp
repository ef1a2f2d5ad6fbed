#include "planning/wrap_path.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/units.hpp"

namespace ropewrap::planning {

Pose spiral_to_tip() {
  // columns: the tip frame's axes in spiral-rope coordinates. Spiral x (rope) = tip y,
  // spiral y (toward the gripper base) = tip -z, so tip x = spiral -z, tip y = spiral x,
  // tip z = spiral -y.
  Pose T = Pose::Identity();
  T.linear() << 0, 1, 0,  //
      0, 0, -1,           //
      -1, 0, 0;
  return T;
}

Pose rod_frame(const Eigen::Vector3d& center, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d y = axis.normalized();
  Eigen::Vector3d z = Eigen::Vector3d::UnitZ() - y.z() * y;
  if (z.norm() < 1e-6) z = Eigen::Vector3d::UnitX() - y.x() * y;  // a vertical rod
  z.normalize();
  Pose T = Pose::Identity();
  T.linear().col(0) = y.cross(z);
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = center;
  return T;
}

Result<JointPath> plan_spiral(const IkSolver& ik,
                              const Pose& T_world_rod,
                              const SpiralParams& spiral,
                              const Eigen::VectorXd& seed,
                              const WrapPathOptions& o) {
  if (o.samples < 4) {
    return make_error(ErrorCode::kInvalidArgument,
                      "spiral samples " + std::to_string(o.samples) + ", expected >= 4");
  }
  if (!T_world_rod.matrix().allFinite()) {
    return make_error(ErrorCode::kInvalidArgument, "the rod pose is not finite");
  }
  const Pose to_tip = spiral_to_tip();
  std::vector<double> thetas;
  std::vector<Pose> targets;
  for (int k = 1; k < o.samples; ++k) {
    thetas.push_back(2 * kPi * k / o.samples);
    targets.push_back(T_world_rod * spiral_pose_in_rod(spiral, thetas.back()) * to_tip);
  }
  const auto rejected_at = [&](const std::string& reason, int k) {
    std::ostringstream m;
    m.precision(4);
    m << reason << " at spiral waypoint " << k << " (theta " << rad_to_deg(thetas[k - 1])
      << " deg)";
    return make_error(ErrorCode::kUnreachable, m.str());
  };
  for (int k = 1; o.check_target && k < o.samples; ++k) {
    if (auto reason = o.check_target(targets[k - 1])) return rejected_at(*reason, k);
  }
  JointPath path;
  Eigen::VectorXd previous = seed;
  for (int k = 1; k < o.samples; ++k) {
    const double theta = thetas[k - 1];
    const Pose& target = targets[k - 1];
    const double wrist = o.wrist_start_rad + (o.wrist_end_rad - o.wrist_start_rad) * k / o.samples;
    auto s = ik.solve(target, previous, FixedJoint{o.wrist_index, wrist});
    if (!s) {
      std::ostringstream m;
      m.precision(4);
      m << "spiral waypoint " << k << " of " << o.samples - 1 << " (theta " << rad_to_deg(theta)
        << " deg, axis 6 " << rad_to_deg(wrist) << " deg): " << s.error().message;
      return make_error(ErrorCode::kUnreachable, m.str());
    }
    if (k > 1) {
      Eigen::Index joint;
      const double step = (s->q - previous).cwiseAbs().maxCoeff(&joint);
      if (step > o.max_joint_step_rad) {
        std::ostringstream m;
        m.precision(3);
        m << "branch jump at spiral waypoint " << k << " (theta " << rad_to_deg(theta)
          << " deg): joint " << ik.arm().joint_names()[joint] << " moves " << rad_to_deg(step)
          << " deg in one step, expected at most " << rad_to_deg(o.max_joint_step_rad);
        return make_error(ErrorCode::kUnreachable, m.str());
      }
    }
    if (o.check_waypoint) {
      if (auto reason = o.check_waypoint(s->q)) return rejected_at(*reason, k);
    }
    previous = s->q;
    path.theta_rad.push_back(theta);
    path.T_world_tip.push_back(target);
    path.q.push_back(s->q);
  }
  return path;
}

}  // namespace ropewrap::planning
