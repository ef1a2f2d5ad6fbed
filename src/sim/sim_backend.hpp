#pragma once
// The simulator as a robot and a camera (DESIGN §1: src/sim implements robot::Camera and
// robot::Robot): the kinematic YuMi plays the session's trajectories, the left gripper's slot
// closes on and releases the real simulated rope, the D415 renders when asked. `reset_rope`
// re-creates the scene with the rope in its initial drape (the operator's unwrap), the arms
// where they were.
//
// With `rope.hold: right_arm` the fixed section's end hangs where the session's right arm
// takes it (SimOptions::fixed_below_rod_m below the rod and fixed_along_rod_m along it, which
// the caller sets to the session's hold, control::ControllerConfig::hold_below_rod_m and
// hold_along_rod_m; SimOptions::right_arm_holds):
// until the right gripper closes there the operator holds it (welded, not drawn); closed, the
// gripper holds it while its finger tips are within the rope's radius + 6 mm of the rope's end,
// and it does not open again. With `right_gripper` (a right gripper clamped 13 mm below the
// rod) and `fixture` the right gripper's commands change nothing.
//
// `truth()` is for evaluation only. `save_state` / `restore_state` carry the whole simulation
// (and the camera's frame count, which seeds its noise) so a session resumes bit-identically.

#include <filesystem>
#include <functional>
#include <memory>

#include "control/session_record.hpp"
#include "planning/arm_model.hpp"
#include "robot/camera.hpp"
#include "robot/robot.hpp"
#include "sim/sim_world.hpp"

namespace ropewrap::sim {

class SimBackend final : public robot::Camera, public robot::Robot {
 public:
  //! The scene with the rope draped and the left gripper parked. Errors: SimWorld::create's,
  //! ArmModel::load's.
  static Result<std::unique_ptr<SimBackend>> create(const Scenario& scenario,
                                                    const SimOptions& options = {});

  Result<RgbdFrame> capture() override;
  Status execute(const planning::JointTrajectory& trajectory) override;
  //! Looks at the gripper every 10 ms of simulated time (play_trajectory_watching).
  Result<std::optional<std::size_t>> execute_watching(const planning::JointTrajectory& trajectory,
                                                      robot::Arm arm,
                                                      const std::vector<double>& stops_s,
                                                      double braking_s) override;
  Status set_gripper(robot::Arm arm, bool closed) override;
  Result<bool> holding(robot::Arm arm) override;
  Status reset_rope() override;
  //! The physics runs on with the arms' joints held.
  Status wait(double seconds) override;
  //! The simulated time, counted on across reset_rope() (which re-creates the scene at time 0);
  //! restore_state() sets it back to the saved state's.
  double clock_s() const override;

  //! Called after the commands of every physics step of execute() (e.g. to film the run).
  void set_observer(std::function<void(double)> observer) { observer_ = std::move(observer); }

  //! The simulator's truth now (evaluation only).
  control::TruthSample truth() const;
  SimWorld& world() { return *world_; }
  int captures() const { return captures_; }

  //! Writes the state atomically to `path`; reads it back (kFileNotFound, kParseError).
  Status save_state(const std::filesystem::path& path) const;
  Status restore_state(const std::filesystem::path& path);

 private:
  SimBackend(Scenario scenario, SimOptions options, planning::ArmModel left);
  Scenario scenario_;
  SimOptions options_;
  planning::ArmModel left_;
  std::unique_ptr<SimWorld> world_;
  int captures_{0};
  double grip_settle_s_{0.3};
  double clock_before_reset_s_{0};  //!< simulated time of the worlds reset_rope() replaced [s]
  std::function<void(double)> observer_;
};

}  // namespace ropewrap::sim
