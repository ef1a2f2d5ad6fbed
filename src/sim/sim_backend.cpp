#include "sim/sim_backend.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/data_paths.hpp"
#include "sim/arm_wrap.hpp"

namespace ropewrap::sim {
namespace {

// the right arm's grasp frame (planning::WrapPlannerOptions::hold_tip_link)
constexpr const char* kRightTipLink = "gripper_r_tip";

}  // namespace

SimBackend::SimBackend(Scenario scenario, SimOptions options, planning::ArmModel left)
    : scenario_(std::move(scenario)), options_(options), left_(std::move(left)) {}

Result<std::unique_ptr<SimBackend>> SimBackend::create(const Scenario& scenario,
                                                       const SimOptions& options) {
  auto left =
      planning::ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "gripper_l_rope"});
  if (!left) return left.error();
  SimOptions o = options;
  if (scenario.rope.hold == FixedHold::kRightArm) {
    // the drape puts the fixed section's end where the session's right arm takes it
    // (options.fixed_below_rod_m, fixed_along_rod_m)
    o.right_arm_holds = true;
  }
  std::unique_ptr<SimBackend> b(new SimBackend(scenario, o, std::move(left).value()));
  if (Status st = b->reset_rope(); !st) return st.error();
  return b;
}

Status SimBackend::reset_rope() {
  InitialGrasp parked;
  parked.grasped = false;
  // the arms stay where they are (the right one may hold the fixed section)
  std::map<std::string, double> joints;
  bool right_closed = false;
  if (world_) {
    joints = world_->arm_joints();
    right_closed = world_->right_gripper_closed();
    clock_before_reset_s_ += world_->time_s();
  }
  world_.reset();
  auto w = SimWorld::create(scenario_, options_, parked);
  if (!w) return w.error();
  world_ = std::move(w).value();
  if (!joints.empty()) {
    if (Status st = world_->set_arm_joints(joints); !st) return st;
  }
  world_->set_right_gripper_closed(right_closed);
  // the drape's first fall; its hanging section still swings ~3 mm per 0.1 s (docs/simulation.md)
  return world_->advance(0.5);
}

double SimBackend::clock_s() const {
  return clock_before_reset_s_ + (world_ ? world_->time_s() : 0.0);  // (none after a failed reset)
}

Result<RgbdFrame> SimBackend::capture() {
  // one noise seed per frame, from the scenario's seed and the frame's number
  auto f = world_->capture(scenario_.seed * 1000 + static_cast<std::uint64_t>(captures_));
  if (f) ++captures_;
  return f;
}

Status SimBackend::execute(const planning::JointTrajectory& trajectory) {
  return play_trajectory(*world_, left_, trajectory, observer_);
}

Result<std::optional<std::size_t>> SimBackend::execute_watching(
    const planning::JointTrajectory& trajectory,
    robot::Arm arm,
    const std::vector<double>& stops_s,
    double braking_s) {
  const auto holds = [&] {
    auto h = holding(arm);
    return !h || h.value();  // a failed look is not a loss: execute() would not stop either
  };
  return play_trajectory_watching(*world_, left_, trajectory, holds, stops_s, braking_s, observer_);
}

Status SimBackend::wait(double seconds) {
  if (!(seconds >= 0) || !std::isfinite(seconds)) {
    std::ostringstream m;
    m << "wait: " << seconds << " s, expected a finite time >= 0";
    return make_error(ErrorCode::kInvalidArgument, m.str());
  }
  return world_->advance(seconds, observer_);
}

Status SimBackend::set_gripper(robot::Arm arm, bool closed) {
  if (arm == robot::Arm::kRight) {
    // the rope's end is welded where the right gripper (the clamped one, the fixture) holds it
    if (!closed) {
      return make_error(
          ErrorCode::kInvalidArgument,
          "the simulated right gripper does not let go of the fixed section (its end is welded)");
    }
    if (!options_.right_arm_holds) return {};
    world_->set_right_gripper_closed(true);
    return world_->advance(grip_settle_s_, observer_);
  }
  return actuate_gripper(*world_, closed, grip_settle_s_, observer_);
}

Result<bool> SimBackend::holding(robot::Arm arm) {
  if (arm == robot::Arm::kRight) {
    if (!options_.right_arm_holds) return true;  // the clamp or the fixture
    return world_->right_gripper_closed() &&
           world_->distance_to_rope_end_m(kRightTipLink) <= world_->slot_capture_radius_m();
  }
  return world_->holds_rope();
}

control::TruthSample SimBackend::truth() const {
  const WrapMetrics m = world_->metrics();
  control::TruthSample t;
  t.gap_m = m.gap_m;
  t.gap_at_front_m = m.gap_at_front_m;
  t.sag_m = m.sag_m;
  t.pitch_m = m.pitch_m;
  t.winding_rad = m.winding_rad;
  t.crossed = m.crossed;
  return t;
}

Status SimBackend::save_state(const std::filesystem::path& path) const {
  std::ostringstream s;
  s.precision(17);  // the clock's offset round-trips exactly
  s << "ropewrap-sim-state 3 " << captures_ << " " << clock_before_reset_s_ << "\n"
    << world_->save_state();
  return write_file_atomically(path, s.str());
}

Status SimBackend::restore_state(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return make_error(ErrorCode::kFileNotFound,
                      "simulator state " + path.string() + " cannot be opened");
  std::string magic;
  int version = 0, captures = 0;
  double clock_before_reset_s = 0;  // version 2 (before the robot had a clock): none kept
  in >> magic >> version >> captures;
  if (version == 3) in >> clock_before_reset_s;
  if (magic != "ropewrap-sim-state" || (version != 2 && version != 3) || in.get() != '\n') {
    return make_error(ErrorCode::kParseError,
                      "simulator state " + path.string() + ": not a ropewrap state file");
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (Status st = world_->restore_state(bytes); !st) return st;
  captures_ = captures;
  clock_before_reset_s_ = clock_before_reset_s;
  return {};
}

}  // namespace ropewrap::sim
