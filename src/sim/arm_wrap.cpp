#include "sim/arm_wrap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "planning/trajectory.hpp"
#include "planning/wrap_path.hpp"

namespace ropewrap::sim {

namespace {

// Poses the robot at time t along a trajectory: the joints, and the left slot on the arm's tip
// when the trajectory moves the left arm. The first failure is kept in `status`.
class TrajectoryCommand {
 public:
  TrajectoryCommand(SimWorld& world, const planning::ArmModel& arm, const planning::JointTrajectory& traj)
      : world_(world), arm_(arm), traj_(traj), moves_slot_(traj.joint_names == arm.joint_names()),
        tip_to_slot_(planning::spiral_to_tip().inverse()) {}
  void operator()(double t) {
    const Eigen::VectorXd q = planning::position_at(traj_, t);
    for (std::size_t j = 0; j < traj_.joint_names.size(); ++j) joints_[traj_.joint_names[j]] = q[static_cast<int>(j)];
    if (Status st = world_.set_arm_joints(joints_); !st && status) status = st;
    if (moves_slot_) world_.set_gripper_pose(arm_.fk(q) * tip_to_slot_);
  }
  Status status;

 private:
  SimWorld& world_;
  const planning::ArmModel& arm_;
  const planning::JointTrajectory& traj_;
  const bool moves_slot_;
  const Pose tip_to_slot_;
  std::map<std::string, double> joints_;
};

}  // namespace

Status play_trajectory(SimWorld& world, const planning::ArmModel& arm, const planning::JointTrajectory& traj,
                       const std::function<void(double)>& observer) {
  if (traj.points.empty()) return make_error(ErrorCode::kInvalidArgument, "an empty trajectory");
  TrajectoryCommand command(world, arm, traj);
  command(0.0);
  if (!command.status) return command.status;
  const double t0 = world.time_s();
  Status st = world.advance(traj.duration_s(), [&](double t) {
    command(t - t0);
    if (observer) observer(t);
  });
  if (!st) return st;
  command(traj.duration_s());
  return command.status;
}

Result<std::optional<std::size_t>> play_trajectory_watching(SimWorld& world, const planning::ArmModel& arm,
                                                            const planning::JointTrajectory& traj,
                                                            const std::function<bool()>& holds,
                                                            const std::vector<double>& stops_s, double braking_s,
                                                            const std::function<void(double)>& observer) {
  if (traj.points.empty()) return make_error(ErrorCode::kInvalidArgument, "an empty trajectory");
  if (!(braking_s > 0) || !std::is_sorted(stops_s.begin(), stops_s.end())) {
    return make_error(ErrorCode::kInvalidArgument, "watching a trajectory: expected a positive braking time and "
                                                   "stops in time order");
  }
  TrajectoryCommand command(world, arm, traj);
  command(0.0);
  if (!command.status) return command.status.error();
  // the steps play_trajectory would take, in chunks with a look at the gripper between them
  // (the same steps and commands: a run that keeps the rope is play_trajectory's, bit for bit)
  constexpr long kWatchEverySteps = 10;
  const double dt = world.options().timestep_s;
  long total = std::lround(traj.duration_s() / dt);
  std::optional<std::size_t> stop;
  double brake_from = 0;
  // braking over [brake_from, brake_from + braking_s]: the speed along the path falls linearly to
  // zero, so the arm comes to rest half a braking time past brake_from, at the stop
  const auto path_time = [&](double t) {
    if (!stop || t <= brake_from) return t;
    const double u = std::min(t - brake_from, braking_s);
    return brake_from + u - u * u / (2 * braking_s);
  };
  const double t0 = world.time_s();
  for (long k = 0; k < total;) {
    const long n = std::min(kWatchEverySteps, total - k);
    Status st = world.advance(static_cast<double>(n) * dt, [&](double t) {
      command(path_time(t - t0));
      if (observer) observer(t);
    });
    if (!st) return st.error();
    k += n;
    if (stop || holds()) continue;
    const double now = static_cast<double>(k) * dt;
    for (std::size_t i = 0; i < stops_s.size(); ++i) {
      if (stops_s[i] - 0.5 * braking_s < now || stops_s[i] > traj.duration_s()) continue;
      stop = i;
      brake_from = stops_s[i] - 0.5 * braking_s;
      total = std::lround((brake_from + braking_s) / dt);
      break;
    }
  }
  command(stop ? stops_s[*stop] : traj.duration_s());
  if (!command.status) return command.status.error();
  return stop;
}

Status actuate_gripper(SimWorld& world, bool close, double seconds, const std::function<void(double)>& observer) {
  world.set_gripper_closed(close);
  return world.advance(seconds, observer);
}

Result<WrapOutcome> run_arm_wrap(SimWorld& world, const planning::WrapMotion& motion, const planning::ArmModel& arm,
                                 const ArmWrapScript& s, const std::function<void(double)>& observer) {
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
  if (motion.segments.empty()) return make_error(ErrorCode::kInvalidArgument, "the wrap motion has no segments");

  world.set_gripper_closed(false);
  bool first = true;
  bool closed = false;
  for (const planning::MotionSegment& seg : motion.segments) {
    if (first) {
      // the arm at the first point, then a settle
      planning::JointTrajectory start = seg.trajectory;
      if (start.points.empty()) return make_error(ErrorCode::kInvalidArgument, "segment '" + seg.name + "' is empty");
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
