#include "sim/scripted_wrap.hpp"

#include <chrono>
#include <cmath>

#include "core/units.hpp"

namespace ropewrap::sim {
namespace {

double cosine_ramp(double u) { return 0.5 * (1 - std::cos(kPi * std::clamp(u, 0.0, 1.0))); }

Pose interpolate(const Pose& a, const Pose& b, double u) {
  Pose T = Pose::Identity();
  T.translation() = (1 - u) * a.translation() + u * b.translation();
  T.linear() =
      Eigen::Quaterniond(a.linear()).slerp(u, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return T;
}

}  // namespace

Result<WrapOutcome> run_scripted_wrap(SimWorld& world,
                                      const planning::SpiralParams& spiral_in,
                                      const WrapScript& s,
                                      const std::function<void(double)>& observer) {
  const auto wall0 = std::chrono::steady_clock::now();
  WrapOutcome out;
  planning::SpiralParams spiral = spiral_in;
  spiral.axial_origin_m = world.axial_departure_m();
  const Pose T_wr = world.rod().T_world_rod;
  const double t0 = world.time_s();
  auto track = [&](double t) {
    out.max_contacts = std::max<double>(out.max_contacts, world.contact_count());
    if (observer) observer(t);
  };
  auto check_held = [&](const char* phase) {
    return world.check_rope_held(std::string("the rope left the gripper during the ") + phase);
  };

  world.set_gripper_closed(true);
  world.set_gripper_pose(T_wr * planning::spiral_pose_in_rod(spiral, 0.0));
  if (Status st = world.advance(s.settle_s, track); !st) return st.error();

  const double t_spiral = world.time_s();
  Status st = world.advance(s.spiral_s, [&](double t) {
    const double theta = 2 * kPi * cosine_ramp((t - t_spiral) / s.spiral_s);
    world.set_gripper_pose(T_wr * planning::spiral_pose_in_rod(spiral, theta));
    track(t);
  });
  if (!st) return st.error();
  if (Status held = check_held("spiral"); !held) return held.error();
  out.at_spiral_end = world.metrics();

  // release: slide straight down along the rope (the gripper's x), keeping the orientation
  const Pose end = T_wr * planning::spiral_pose_in_rod(spiral, 2 * kPi);
  const Eigen::Vector3d slide_dir = end.linear().col(0);
  const double t_slide = world.time_s();
  st = world.advance(s.slide_s, [&](double t) {
    Pose T = end;
    T.translation() += s.slide_m * cosine_ramp((t - t_slide) / s.slide_s) * slide_dir;
    world.set_gripper_pose(T);
    track(t);
  });
  if (!st) return st.error();
  if (Status held = check_held("release slide"); !held) return held.error();

  world.set_gripper_closed(false);
  const Pose open_pose = world.gripper_pose();
  Pose away = open_pose;
  away.translation() += 0.15 * open_pose.linear().col(1) + Eigen::Vector3d(0.05, 0, 0.05);
  const double t_open = world.time_s();
  st = world.advance(s.withdraw_s, [&](double t) {
    world.set_gripper_pose(interpolate(open_pose, away, cosine_ramp((t - t_open) / s.withdraw_s)));
    track(t);
  });
  if (!st) return st.error();
  world.set_gripper_pose(pose_from_xyz_rpy({0.30, 0.40, 0.25}, {0, 0, 0}));  // parked, out of view
  st = world.advance(s.final_settle_s, track);
  if (!st) return st.error();

  out.metrics = world.metrics();
  out.sim_time_s = world.time_s() - t0;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace ropewrap::sim
