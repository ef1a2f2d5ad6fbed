#include "planning/aux_motions.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace ropewrap::planning {

std::vector<Pose> straight_line(const Pose& a, const Pose& b, double step_m) {
  const double length = (b.translation() - a.translation()).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / std::max(1e-4, step_m))));
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  std::vector<Pose> out;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    Pose T = Pose::Identity();
    T.linear() = qa.slerp(t, qb).toRotationMatrix();
    T.translation() = (1 - t) * a.translation() + t * b.translation();
    out.push_back(T);
  }
  return out;
}

PickPoses pick_poses(const Pose& T_world_rod,
                     const SpiralParams& spiral,
                     int samples,
                     const Eigen::Vector3d& p_world_grasp,
                     const AuxOptions& o) {
  PickPoses p;
  p.grasp = T_world_rod * spiral_pose_in_rod(spiral, 0.0);
  p.grasp.translation() = p_world_grasp;
  p.entry = p.grasp;
  // the rope frame's y points toward the gripper base, z away from the rope's plane
  p.entry.translation() +=
      o.entry_back_m * p.grasp.linear().col(1) - o.entry_side_m * p.grasp.linear().col(2);
  p.connection = T_world_rod * spiral_pose_in_rod(spiral, 2 * kPi / samples);
  return p;
}

std::vector<Pose> release_line(const Pose& spiral_end, const AuxOptions& o) {
  Pose end = spiral_end;
  end.translation() += o.slide_m * spiral_end.linear().col(0);  // down the rope
  return straight_line(spiral_end, end, o.step_m);
}

Pose withdraw_pose(const Pose& after_slide, const AuxOptions& o) {
  Pose away = after_slide;
  away.translation() += o.withdraw_m * after_slide.linear().col(1) +
                        o.withdraw_lift_m * Eigen::Vector3d(1, 0, 1).normalized();
  return away;
}

std::vector<Pose> alignment_poses(const Pose& T_world_rod,
                                  const Pose& T_world_gripper,
                                  double r,
                                  double rope_axial_m,
                                  const AuxOptions& o) {
  // the gripper's side faces the section: its current orientation turned by align_turn_rad
  // about the vertical
  Pose turned = T_world_gripper;
  turned.linear() =
      Eigen::AngleAxisd(o.align_turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      turned.linear();
  const auto at = [&](double x) {
    Pose P = turned;
    P.translation() = T_world_rod * Eigen::Vector3d(x, rope_axial_m, -r - o.align_below_m);
    return P;
  };
  return {at(r + o.align_front_m), at(r), at(r + o.align_front_m)};  // away the way it came
}

}  // namespace ropewrap::planning
