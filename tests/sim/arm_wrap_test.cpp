// The scripted wrap executed by the kinematic YuMi's left arm (issue: `sim-wrap --arm`, wrap
// metrics within 0.3 rope diameters of the floating gripper's for the same R, L′ and a).

#include "sim/arm_wrap.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "core/scenario.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::sim {
namespace {

struct ArmCase {
  const char* scenario;
  // an R the L'/R search accepts as asked: the first feasible one from R0 for the yarns; the
  // paracord's near the rod (r + 2 mm), where its turn lies on the rod. A loose paracord coil
  // (R0) reacts to the alignment push, which the floating gripper's script does not make.
  double radius_mm;
  double advance_mm;
};

void PrintTo(const ArmCase& c, std::ostream* os) {
  *os << c.scenario << " a " << c.advance_mm << " mm";
}

Scenario paper(const std::string& name) {
  auto sc = load_scenario(data_path("scenarios/paper/" + name + ".yaml"));
  EXPECT_TRUE(sc.ok()) << sc.error().brief();
  return sc.value();
}

planning::WrapPlanner planner_for(const Scenario& sc) {
  auto p = planning::WrapPlanner::create(
      data_path("robots/yumi/yumi.urdf"),
      data_path("robots/yumi/home.yaml"),
      {sc.rod.center_m, sc.rod.axis(), sc.rod.radius_m, sc.rod.length_m});
  EXPECT_TRUE(p.ok()) << p.error().brief();
  return std::move(p).value();
}

class ArmWrap : public ::testing::TestWithParam<ArmCase> {};

TEST_P(ArmWrap, MetricsMatchTheFloatingGripperWithinAThirdOfADiameter) {
  const ArmCase c = GetParam();
  Scenario sc = paper(c.scenario);
  sc.camera.noise = false;
  SimOptions physics;
  physics.render = false;
  planning::SpiralParams spiral;
  spiral.radius_m = 1e-3 * c.radius_mm;
  spiral.lprime_m = 0.06;
  spiral.advance_m = 1e-3 * c.advance_mm;

  auto floating = SimWorld::create(sc, physics, {true, spiral.radius_m, spiral.lprime_m});
  ASSERT_TRUE(floating.ok()) << floating.error().brief();
  auto reference = run_scripted_wrap(*floating.value(), spiral);
  ASSERT_TRUE(reference.ok()) << reference.error().brief();

  auto world = SimWorld::create(sc, physics, {false, spiral.radius_m, spiral.lprime_m});
  ASSERT_TRUE(world.ok()) << world.error().brief();
  const planning::WrapPlanner planner = planner_for(sc);
  planning::SpiralParams start = spiral;
  start.axial_origin_m = world.value()->axial_departure_m();
  const double d = sc.rope.properties.diameter_m;
  auto motion = planner.plan(start, [&](const planning::SpiralParams& s) {
    return planning::geometric_grasp_point(planner.T_world_rod(), sc.rod.radius_m, d, s);
  });
  ASSERT_TRUE(motion.ok()) << motion.error().brief();
  ASSERT_NEAR(motion->spiral.spiral.radius_m, spiral.radius_m, 1e-12) << "the search moved R";
  ASSERT_NEAR(motion->spiral.spiral.lprime_m, spiral.lprime_m, 1e-12) << "the search moved L'";
  auto arm = run_arm_wrap(*world.value(), motion.value(), planner.arm());
  ASSERT_TRUE(arm.ok()) << arm.error().brief();

  const WrapMetrics& a = arm->metrics;
  const WrapMetrics& f = reference->metrics;
  ASSERT_TRUE(a.gap_m && f.gap_m && a.sag_m && f.sag_m);
  EXPECT_NEAR(*a.gap_m, *f.gap_m, 0.3 * d);
  EXPECT_NEAR(*a.sag_m, *f.sag_m, 0.3 * d);
  EXPECT_EQ(a.crossed, f.crossed);
  EXPECT_NEAR(a.winding_rad, f.winding_rad, 0.2);
  // the arm really moved the rope around the rod: one more turn than the drape's half turn
  EXPECT_GT(a.winding_rad, 2 * 3.14159 + 2.5);
}

INSTANTIATE_TEST_SUITE_P(PaperRods,
                         ArmWrap,
                         ::testing::Values(ArmCase{"rod1_rope1", 26.5, 20},
                                           ArmCase{"rod1_rope2", 26.5, 10},
                                           ArmCase{"rod2_rope3", 19.0, 10}));

// The rope hanging free and the arm at home: what a wrap starts from.
class ArmWrapStart : public ::testing::Test {
 protected:
  void SetUp() override {
    SimOptions physics;
    physics.render = false;
    auto w = SimWorld::create(sc_, physics, {false, 0.0265, 0.06});
    ASSERT_TRUE(w.ok()) << w.error().brief();
    world_ = std::move(w).value();
  }
  Scenario sc_ = paper("rod1_rope1");
  std::unique_ptr<SimWorld> world_;
  const planning::WrapPlanner planner_ = planner_for(sc_);
};

TEST_F(ArmWrapStart, AMotionWithoutSegmentsMovesNothing) {
  const double t0 = world_->time_s();
  auto r = run_arm_wrap(*world_, planning::WrapMotion{}, planner_.arm());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(world_->time_s(), t0);
}

TEST_F(ArmWrapStart, AJointTheRobotLacksIsRejectedBeforeAnyStep) {
  planning::WrapMotion motion;
  planning::MotionSegment seg;
  seg.name = "approach";
  seg.trajectory.joint_names = planner_.arm().joint_names();
  seg.trajectory.joint_names[2] = "no_such_joint";
  planning::TrajectoryPoint p;
  p.q = planner_.home();
  p.qd = Eigen::VectorXd::Zero(p.q.size());
  p.qdd = p.qd;
  seg.trajectory.points = {p};
  motion.segments.push_back(seg);
  const double t0 = world_->time_s();
  auto r = run_arm_wrap(*world_, motion, planner_.arm());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("no_such_joint"), std::string::npos) << r.error().brief();
  EXPECT_EQ(world_->time_s(), t0);
}

// The approach of a planned wrap (2.7 s from home, the rope untouched): a trajectory to watch.
planning::JointTrajectory approach_of(const planning::WrapPlanner& planner) {
  planning::SpiralParams start;
  start.radius_m = 0.0265;
  start.advance_m = 0.02;
  auto m = planner.plan(start, [&](const planning::SpiralParams& sp) {
    return planning::geometric_grasp_point(
        planner.T_world_rod(), planner.rod().radius_m, 0.007, sp);
  });
  EXPECT_TRUE(m.ok()) << m.error().brief();
  return m.ok() ? m->segments.front().trajectory : planning::JointTrajectory{};
}

TEST_F(ArmWrapStart, AWatchedTrajectoryThatKeepsHoldingStepsExactlyAsPlayTrajectory) {
  const planning::JointTrajectory approach = approach_of(planner_);
  ASSERT_FALSE(approach.points.empty());
  SimOptions physics;
  physics.render = false;
  auto other = SimWorld::create(sc_, physics, {false, 0.0265, 0.06});
  ASSERT_TRUE(other.ok()) << other.error().brief();
  ASSERT_TRUE(play_trajectory(*world_, planner_.arm(), approach).ok());
  auto watched = play_trajectory_watching(
      *other.value(), planner_.arm(), approach, [] { return true; }, {0.5, 1.0, 1.5}, 0.3);
  ASSERT_TRUE(watched.ok()) << watched.error().brief();
  EXPECT_FALSE(watched->has_value());
  EXPECT_EQ(other.value()->save_state(), world_->save_state());
}

TEST_F(ArmWrapStart, ALossBrakesTheArmAlongThePathToRestAtTheNextStopItCanReach) {
  const planning::JointTrajectory approach = approach_of(planner_);
  ASSERT_FALSE(approach.points.empty());
  const double t0 = world_->time_s();
  // the gripper "lets go" 0.8 s in: 1.0 s is the first stop still half a braking time ahead
  const auto holds = [&] { return world_->time_s() - t0 < 0.8 - 1e-9; };
  auto stopped =
      play_trajectory_watching(*world_, planner_.arm(), approach, holds, {0.5, 1.0, 1.5}, 0.3);
  ASSERT_TRUE(stopped.ok()) << stopped.error().brief();
  ASSERT_TRUE(stopped->has_value());
  EXPECT_EQ(stopped->value(), 1u);
  EXPECT_NEAR(world_->time_s() - t0, 1.0 - 0.15 + 0.3, 1e-9);  // braking from 0.85 s for 0.3 s
  const Eigen::VectorXd q = planning::position_at(approach, 1.0);
  const auto& joints = world_->arm_joints();
  for (std::size_t j = 0; j < approach.joint_names.size(); ++j) {
    EXPECT_NEAR(joints.at(approach.joint_names[j]), q[static_cast<int>(j)], 1e-12)
        << approach.joint_names[j];
  }
}

TEST_F(ArmWrapStart, WatchingWithoutABrakingTimeIsRejectedBeforeAnyStep) {
  const planning::JointTrajectory approach = approach_of(planner_);
  const double t0 = world_->time_s();
  auto r = play_trajectory_watching(
      *world_, planner_.arm(), approach, [] { return true; }, {1.0}, 0.0);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(world_->time_s(), t0);
}

}  // namespace
}  // namespace ropewrap::sim
