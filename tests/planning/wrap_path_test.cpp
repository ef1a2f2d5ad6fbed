// The spiral in joint space for the YuMi left arm at the paper scenarios' rod.

#include "planning/wrap_path.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "core/units.hpp"

namespace ropewrap::planning {
namespace {

IkSolver left_rope_ik() {
  auto arm = ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "gripper_l_rope"});
  EXPECT_TRUE(arm.ok()) << arm.error().brief();
  IkOptions o;
  o.timeout_s = 0.05;
  return IkSolver(arm.value(), o);
}

Eigen::VectorXd home() {
  Eigen::VectorXd q(7);
  q << -1.4069, -2.0969, 0.7069, 0.2969, 0, 0, 0;
  return q;
}

SpiralParams first_wrap(double r_rod) {
  SpiralParams s;
  s.radius_m = 1.5 * r_rod;
  s.lprime_m = 0.06;
  s.advance_m = 0.02;
  s.axial_origin_m = -0.02;
  return s;
}

TEST(WrapPath, EveryWaypointOfThePapersFirstWrapSolvesOnOneBranch) {
  const IkSolver ik = left_rope_ik();
  const Pose rod = rod_frame({0.45, 0.02, 0.40}, Eigen::Vector3d::UnitY());
  auto path = plan_spiral(ik, rod, first_wrap(0.021), home());
  ASSERT_TRUE(path.ok()) << path.error().brief();
  ASSERT_EQ(path->q.size(), 71u);
  for (std::size_t k = 0; k < path->q.size(); ++k) {
    const Pose reached = ik.arm().fk(path->q[k]);
    EXPECT_LT((reached.translation() - path->T_world_tip[k].translation()).norm(), 1e-4) << k;
    EXPECT_TRUE(ik.arm().within_limits(path->q[k]));
    if (k > 0) {
      EXPECT_LT((path->q[k] - path->q[k - 1]).cwiseAbs().maxCoeff(), deg_to_rad(25)) << k;
    }
  }
  // axis 6 runs from 216 deg toward -144 deg, 5 deg per waypoint
  EXPECT_NEAR(rad_to_deg(path->q.front()[6]), 211.0, 1e-6);
  EXPECT_NEAR(rad_to_deg(path->q.back()[6]), -139.0, 1e-6);
}

TEST(WrapPath, StepLargerThanTheBranchLimitIsRejectedNamingTheJoint) {
  const IkSolver ik = left_rope_ik();
  const Pose rod = rod_frame({0.45, 0.02, 0.40}, Eigen::Vector3d::UnitY());
  WrapPathOptions o;
  o.max_joint_step_rad = deg_to_rad(10);  // the spiral's start moves joint 7 by 24 deg per step
  auto path = plan_spiral(ik, rod, first_wrap(0.021), home(), o);
  ASSERT_FALSE(path.ok());
  EXPECT_NE(path.error().message.find("branch jump at spiral waypoint 2"), std::string::npos)
      << path.error().brief();
  EXPECT_NE(path.error().message.find("yumi_joint_7_l"), std::string::npos) << path.error().brief();
}

// The tip-pose test runs over every waypoint before any IK: a spiral out of reach that the test
// rejects fails with the test's reason, not with an IK failure.
TEST(WrapPath, TipPoseTestRejectsBeforeAnyIk) {
  const IkSolver ik = left_rope_ik();
  const Pose rod = rod_frame({0.95, 0.02, 0.40}, Eigen::Vector3d::UnitY());
  WrapPathOptions o;
  int calls = 0;
  o.check_target = [&](const Pose& T) -> std::optional<std::string> {
    ++calls;
    if (T.translation().z() < 0.40 - 0.021 - 0.05) return std::string("below the test plane");
    return std::nullopt;
  };
  auto path = plan_spiral(ik, rod, first_wrap(0.021), home(), o);
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(path.error().message.find("below the test plane at spiral waypoint 1 (theta 5 deg)"),
            std::string::npos)
      << path.error().message;
  EXPECT_EQ(calls, 1);
}

TEST(WrapPath, RodFrameHasYAlongTheAxisAndZUp) {
  const Pose T = rod_frame({0.45, 0.02, 0.4}, Eigen::Vector3d(0.1736, 0.9848, 0));
  EXPECT_NEAR(T.linear().col(1).dot(Eigen::Vector3d(0.1736, 0.9848, 0).normalized()), 1.0, 1e-9);
  EXPECT_NEAR(T.linear().col(2).z(), 1.0, 1e-9);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9);
}

TEST(WrapPath, RodOutOfReachNamesTheWaypoint) {
  const IkSolver ik = left_rope_ik();
  const Pose rod = rod_frame({0.95, 0.02, 0.40}, Eigen::Vector3d::UnitY());
  auto path = plan_spiral(ik, rod, first_wrap(0.021), home());
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(path.error().message.find("spiral waypoint 1 of 71"), std::string::npos)
      << path.error().brief();
}

}  // namespace
}  // namespace ropewrap::planning
