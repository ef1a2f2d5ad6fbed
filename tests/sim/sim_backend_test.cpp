// The simulator as the session's robot: its clock, and with `hold: right_arm` the right arm's
// planned grasp of the fixed section, which runs on the kinematic YuMi, its gripper holding the
// rope only where the rope's end is.

#include "sim/sim_backend.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "core/data_paths.hpp"
#include "core/scenario.hpp"
#include "planning/wrap_planner.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap::sim {
namespace {

class SimBackendClock : public testing::TempDirTest {};

TEST_F(SimBackendClock, CountsSimulatedTimeOnAcrossAnUnwrapAndBackToASavedState) {
  auto sc = load_scenario(data_path("scenarios/paper/rod1_rope1.yaml"));
  ASSERT_TRUE(sc.ok()) << sc.error().brief();
  SimOptions o;
  o.render = false;
  auto b = SimBackend::create(sc.value(), o);
  ASSERT_TRUE(b.ok()) << b.error().brief();
  SimBackend& robot = *b.value();
  EXPECT_NEAR(robot.clock_s(), 0.5, 1e-9);  // the drape's rest
  ASSERT_TRUE(robot.set_gripper(robot::Arm::kLeft, true).ok());
  EXPECT_NEAR(robot.clock_s(), 0.8, 1e-9);  // and the gripper's 0.3 s
  // the unwrap re-creates the scene at time 0; the clock counts on, with the new drape's rest
  ASSERT_TRUE(robot.reset_rope().ok());
  EXPECT_NEAR(robot.world().time_s(), 0.5, 1e-9);
  EXPECT_NEAR(robot.clock_s(), 1.3, 1e-9);
  const std::filesystem::path state = dir_ / "state";
  ASSERT_TRUE(robot.save_state(state).ok());
  const double saved = robot.clock_s();
  ASSERT_TRUE(robot.set_gripper(robot::Arm::kLeft, false).ok());
  ASSERT_TRUE(robot.reset_rope().ok());
  EXPECT_NEAR(robot.clock_s(), 2.1, 1e-9);
  ASSERT_TRUE(robot.restore_state(state).ok());
  EXPECT_EQ(robot.clock_s(), saved);
  // a state file of the version before the clock ("ropewrap-sim-state 2 <captures>") restores
  // with no earlier worlds counted: the clock is the saved world's time
  std::ifstream in(state, std::ios::binary);
  std::string header;
  std::getline(in, header);
  ASSERT_EQ(header.rfind("ropewrap-sim-state 3 ", 0), 0u) << header;
  const std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::filesystem::path old = dir_ / "old_state";
  std::ofstream(old, std::ios::binary) << "ropewrap-sim-state 2 " << robot.captures() << "\n"
                                       << rest;
  ASSERT_TRUE(robot.restore_state(old).ok());
  EXPECT_NEAR(robot.clock_s(), 0.5, 1e-9);
}

class RightArmHold : public ::testing::Test {
 protected:
  void SetUp() override {
    auto sc = load_scenario(data_path("scenarios/paper/rod1_rope1.yaml"));
    ASSERT_TRUE(sc.ok()) << sc.error().brief();
    scenario_ = sc.value();
    scenario_.rope.hold = FixedHold::kRightArm;
    SimOptions o;
    o.render = false;
    o.fixed_below_rod_m = planning::HoldOptions{}.below_rod_m;  // where the planner's hold takes it
    auto b = SimBackend::create(scenario_, o);
    ASSERT_TRUE(b.ok()) << b.error().brief();
    backend_ = std::move(b).value();
    auto p = planning::WrapPlanner::create(data_path("robots/yumi/yumi.urdf"),
                                           data_path("robots/yumi/home.yaml"),
                                           {scenario_.rod.center_m,
                                            scenario_.rod.axis(),
                                            scenario_.rod.radius_m,
                                            scenario_.rod.length_m});
    ASSERT_TRUE(p.ok()) << p.error().brief();
    planner_.emplace(std::move(p).value());
  }

  //! Plans the hold `offset_m` along the rod from where the drape lays the section, runs it and
  //! closes the right gripper.
  void hold_at(double offset_m) {
    const double d = scenario_.rope.properties.diameter_m;
    const double axial_m = planning::fixed_section_axial_m(
        backend_->world().axial_departure_m(), d, scenario_.rope.prewraps);
    auto hold = planner_->hold_fixed_section(d, axial_m + offset_m);
    ASSERT_TRUE(hold.ok()) << hold.error().brief();
    ASSERT_TRUE(backend_->execute(hold->approach).ok());
    ASSERT_TRUE(backend_->execute(hold->pick).ok());
    ASSERT_TRUE(backend_->set_gripper(robot::Arm::kRight, true).ok());
  }

  Scenario scenario_;
  std::unique_ptr<SimBackend> backend_;
  std::optional<planning::WrapPlanner> planner_;
};

TEST_F(RightArmHold, TheRightGripperClosedAtTheSectionHoldsItAndKeepsItThroughAnUnwrap) {
  ASSERT_NO_FATAL_FAILURE(hold_at(0.0));
  // the finger tips close within 2 mm of the rope's end (the plan used the scene's rod)
  EXPECT_LT(backend_->world().distance_to_rope_end_m("gripper_r_tip"), 0.002);
  auto held = backend_->holding(robot::Arm::kRight);
  ASSERT_TRUE(held.ok());
  EXPECT_TRUE(held.value());
  // the operator's unwrap re-drapes the rope; the arm stays where it holds
  ASSERT_TRUE(backend_->reset_rope().ok());
  held = backend_->holding(robot::Arm::kRight);
  ASSERT_TRUE(held.ok());
  EXPECT_TRUE(held.value());
  // it does not let go
  auto open = backend_->set_gripper(robot::Arm::kRight, false);
  ASSERT_FALSE(open.ok());
  EXPECT_EQ(open.error().code, ErrorCode::kInvalidArgument);
}

TEST_F(RightArmHold, ARightGripperClosedBesideTheSectionHoldsNothing) {
  ASSERT_NO_FATAL_FAILURE(hold_at(0.02));  // 20 mm along the rod from the section
  EXPECT_GT(backend_->world().distance_to_rope_end_m("gripper_r_tip"), 0.015);
  auto held = backend_->holding(robot::Arm::kRight);
  ASSERT_TRUE(held.ok());
  EXPECT_FALSE(held.value());
}

}  // namespace
}  // namespace ropewrap::sim
