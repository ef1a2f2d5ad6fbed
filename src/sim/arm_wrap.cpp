#include "sim/arm_wrap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "planning/trajectory.hpp"
#include "planning/wrap_path.hpp"

namespace ropewrap::sim {

namespace {

// What play_trajectory_watching looks at, and where it may stop.
struct Watch {
  const std::function<bool()>& holds;
  const std::vector<double>& stops_s;
  double braking_s;
};

// play_trajectory, and play_trajectory_watching when `watch` is given: the same physics steps,
// in one call of advance() or in chunks with a look at the gripper between them (a run that
// keeps holding steps exactly as an unwatched one). The stop's index, or nothing.
Result<std::optional<std::size_t>> play(SimWorld& world,
                                        const planning::ArmModel& arm,
                                        const planning::JointTrajectory& traj,
                                        const Watch* watch,
                                        const std::function<void(double)>& observer) {
  if (traj.points.empty()) return make_error(ErrorCode::kInvalidArgument, "an empty trajectory");
  const bool moves_slot = traj.joint_names == arm.joint_names();
  const Pose tip_to_slot = planning::spiral_to_tip().inverse();
  std::map<std::string, double> joints;
  Status command_status;
  auto command = [&](double t_in) {
    const Eigen::VectorXd q = planning::position_at(traj, t_in);
    for (std::size_t j = 0; j < traj.joint_names.size(); ++j)
      joints[traj.joint_names[j]] = q[static_cast<int>(j)];
    if (Status st = world.set_arm_joints(joints); !st && command_status) command_status = st;
    if (moves_slot) world.set_gripper_pose(arm.fk(q) * tip_to_slot);
  };
  command(0.0);
  if (!command_status) return command_status.error();
  constexpr long kWatchEverySteps = 10;
  const double dt = world.options().timestep_s;
  long total = std::lround(traj.duration_s() / dt);
  std::optional<std::size_t> stop;
  double brake_from = 0;
  // braking over [brake_from, brake_from + braking_s]: the speed along the path falls linearly to
  // zero, so the arm comes to rest half a braking time past brake_from, at the stop
  const auto path_time = [&](double t) {
    if (!stop || t <= brake_from) return t;
    const double u = std::min(t - brake_from, watch->braking_s);
    return brake_from + u - u * u / (2 * watch->braking_s);
  };
  const double t0 = world.time_s();
  for (long k = 0; k < total;) {
    const long n = watch ? std::min(kWatchEverySteps, total - k) : total;
    Status st = world.advance(static_cast<double>(n) * dt, [&](double t) {
      command(path_time(t - t0));
      if (observer) observer(t);
    });
    if (!st) return st.error();
    k += n;
    if (!watch || stop || watch->holds()) continue;
    const double now = static_cast<double>(k) * dt;
    const std::vector<double>& stops = watch->stops_s;
    for (std::size_t i = 0; i < stops.size(); ++i) {
      if (stops[i] - 0.5 * watch->braking_s < now || stops[i] > traj.duration_s()) continue;
      stop = i;
      brake_from = stops[i] - 0.5 * watch->braking_s;
      total = std::lround((brake_from + watch->braking_s) / dt);
      break;
    }
  }
  command(stop ? watch->stops_s[*stop] : traj.duration_s());
  if (!command_status) return command_status.error();
  return stop;
}

}  // namespace

Status play_trajectory(SimWorld& world,
                       const planning::ArmModel& arm,
                       const planning::JointTrajectory& traj,
                       const std::function<void(double)>& observer) {
  auto played = play(world, arm, traj, nullptr, observer);
  if (!played) return played.error();
  return {};
}

Result<std::optional<std::size_t>> play_trajectory_watching(
    SimWorld& world,
    const planning::ArmModel& arm,
    const planning::JointTrajectory& traj,
    const std::function<bool()>& holds,
    const std::vector<double>& stops_s,
    double braking_s,
    const std::function<void(double)>& observer) {
  if (!(braking_s > 0) || !std::is_sorted(stops_s.begin(), stops_s.end())) {
    return make_error(ErrorCode::kInvalidArgument,
                      "watching a trajectory: expected a positive braking time and "
                      "stops in time order");
  }
  const Watch watch{holds, stops_s, braking_s};
  return play(world, arm, traj, &watch, observer);
}

Status actuate_gripper(SimWorld& world,
                       bool close,
                       double seconds,
                       const std::function<void(double)>& observer) {
  world.set_gripper_closed(close);
  return world.advance(seconds, observer);
}

Result<WrapOutcome> run_arm_wrap(SimWorld& world,
                                 const planning::WrapMotion& motion,
                                 const planning::ArmModel& arm,
                                 const ArmWrapScript& s,
                                 const std::function<void(double)>& observer) {
  const auto wall0 = std::chrono::steady_clock::now();
  WrapOutcome out;
  const double t0 = world.time_s();
  auto track = [&](double t) {
    out.max_contacts = std::max<double>(out.max_contacts, world.contact_count());
    if (observer) observer(t);
  };
  auto check_held = [&](const std::string& phase) {
    return world.check_rope_held("the rope is not in the gripper after the " + phase);
  };
  if (motion.segments.empty())
    return make_error(ErrorCode::kInvalidArgument, "the wrap motion has no segments");

  world.set_gripper_closed(false);
  bool first = true;
  bool closed = false;
  for (const planning::MotionSegment& seg : motion.segments) {
    if (first) {
      // the arm at the first point, then a settle
      planning::JointTrajectory start = seg.trajectory;
      if (start.points.empty())
        return make_error(ErrorCode::kInvalidArgument, "segment '" + seg.name + "' is empty");
      start.points.resize(1);
      if (Status st = play_trajectory(world, arm, start); !st) return st.error();
      if (Status st = world.advance(s.settle_s, track); !st) return st.error();
      first = false;
    }
    if (Status st = play_trajectory(world, arm, seg.trajectory, track); !st) return st.error();
    if (closed && (seg.name == "spiral" || seg.name == "release")) {
      if (Status held = check_held(seg.name); !held) return held.error();
    }
    if (seg.name == "spiral") out.at_spiral_end = world.metrics();
    if (seg.after == planning::GripperCommand::kNone) continue;
    closed = seg.after == planning::GripperCommand::kClose;
    if (Status w = actuate_gripper(world, closed, s.grip_settle_s, track); !w) return w.error();
    if (closed) {
      if (Status held = check_held(seg.name); !held) return held.error();
    }
  }
  if (Status st = world.advance(s.final_settle_s, track); !st) return st.error();
  out.metrics = world.metrics();
  out.sim_time_s = world.time_s() - t0;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace ropewrap::sim
