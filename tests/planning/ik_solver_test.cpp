// The TRAC-IK-class solver on the YuMi arms: solve rate on random reachable poses in 7- and
// 6-joint modes, limits, the Distance mode, and the errors. (Rates against the 5 ms deadline
// are benchmarks, `BM_IK`; these tests give the solver 50 ms so a busy machine cannot fail them.)

#include "planning/ik_solver.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/data_paths.hpp"

namespace ropewrap::planning {
namespace {

ArmModel left_arm() {
  return ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "yumi_link_7_l"}).value();
}

Eigen::VectorXd random_q(const ArmModel& a, std::mt19937_64& rng) {
  Eigen::VectorXd q(a.dof());
  for (int i = 0; i < a.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(a.lower()[i], a.upper()[i])(rng);
  return q;
}

double twist_error(const Pose& a, const Pose& b) {
  const Eigen::AngleAxisd d(a.linear().transpose() * b.linear());
  return std::max((a.translation() - b.translation()).cwiseAbs().maxCoeff(), d.angle());
}

IkOptions generous() {
  IkOptions o;
  o.timeout_s = 0.05;
  return o;
}

TEST(IkSolver, SolvesRandomReachablePosesWithinLimits) {
  const ArmModel arm = left_arm();
  const IkSolver ik(arm, generous());
  const Eigen::VectorXd mid = 0.5 * (arm.lower() + arm.upper());
  std::mt19937_64 rng(7);
  int solved = 0;
  const int n = 300;
  for (int k = 0; k < n; ++k) {
    const Pose target = arm.fk(random_q(arm, rng));
    auto s = ik.solve(target, mid);
    if (!s.ok()) continue;
    ++solved;
    EXPECT_TRUE(arm.within_limits(s->q));
    EXPECT_LT(twist_error(arm.fk(s->q), target), 2e-5);
  }
  EXPECT_GE(solved, n - 1) << solved << " of " << n;
}

TEST(IkSolver, SixJointModeKeepsThePrescribedAxisSix) {
  const ArmModel arm = left_arm();
  const IkSolver ik(arm, generous());
  const Eigen::VectorXd mid = 0.5 * (arm.lower() + arm.upper());
  std::mt19937_64 rng(11);
  int solved = 0;
  const int n = 200;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd truth = random_q(arm, rng);
    auto s = ik.solve(arm.fk(truth), mid, FixedJoint{6, truth[6]});
    if (!s.ok()) continue;
    ++solved;
    EXPECT_DOUBLE_EQ(s->q[6], truth[6]);
    EXPECT_LT(twist_error(arm.fk(s->q), arm.fk(truth)), 2e-5);
  }
  EXPECT_GE(solved, n - 2) << solved << " of " << n;
}

TEST(IkSolver, DistanceModeReturnsTheSolutionNearestTheSeed) {
  const ArmModel arm = left_arm();
  IkOptions o = generous();
  o.solve_type = IkSolveType::kDistance;
  o.timeout_s = 0.01;
  const IkSolver ik(arm, o);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd truth = random_q(arm, rng);
    Eigen::VectorXd seed = truth;
    seed.array() += 0.05;  // the previous waypoint, a little away
    seed = seed.cwiseMax(arm.lower()).cwiseMin(arm.upper());
    auto s = ik.solve(arm.fk(truth), seed);
    ASSERT_TRUE(s.ok()) << s.error().brief();
    EXPECT_LE((s->q - seed).norm(), (truth - seed).norm() + 1e-3)
        << "a farther branch was returned";
  }
}

TEST(IkSolver, SameQueryGivesTheSameAnswer) {
  const ArmModel arm = left_arm();
  const IkSolver a(arm, generous()), b(arm, generous());
  std::mt19937_64 rng(5);
  const Pose target = arm.fk(random_q(arm, rng));
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(7);
  EXPECT_EQ(a.solve(target, seed).value().q, b.solve(target, seed).value().q);
}

//! The left arm asked for a pose 2 m in front of the robot, out of its reach.
Result<IkSolution> solve_out_of_reach(const IkOptions& o) {
  return IkSolver(left_arm(), o)
      .solve(pose_from_xyz_rpy({2.0, 0, 0.4}, {0, 0, 0}), Eigen::VectorXd::Zero(7));
}

TEST(IkSolver, UnreachableTargetNamesTheBestError) {
  IkOptions o;
  o.timeout_s = 0.005;
  auto s = solve_out_of_reach(o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(s.error().message.find("best twist error"), std::string::npos) << s.error().brief();
}

TEST(IkSolver, AnAttemptBudgetEndsAnUnreachableQueryLongBeforeItsDeadline) {
  IkOptions o;
  o.timeout_s = 10.0;  // without the budget this query would run for 10 s
  o.max_attempts = 6;
  auto s = solve_out_of_reach(o);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kUnreachable);
  // the budget, not the deadline, ended it: 10 s hold thousands of attempts
  EXPECT_NE(s.error().message.find("in 6 attempts"), std::string::npos) << s.error().brief();
}

TEST(IkSolver, AnAttemptBudgetGivesTheSameAnswersAsTheDeadlineOnReachablePoses) {
  const ArmModel arm = left_arm();
  IkOptions budget = generous();
  budget.max_attempts = 24;
  const IkSolver a(arm, generous()), b(arm, budget);
  const Eigen::VectorXd mid = 0.5 * (arm.lower() + arm.upper());
  std::mt19937_64 rng(13);
  for (int k = 0; k < 100; ++k) {
    const Pose target = arm.fk(random_q(arm, rng));
    auto sa = a.solve(target, mid);
    auto sb = b.solve(target, mid);
    ASSERT_EQ(sa.ok(), sb.ok()) << "pose " << k;
    if (sa.ok()) {
      EXPECT_EQ(sa->q, sb->q) << "pose " << k;
    }
  }
}

TEST(IkSolver, NonFiniteTargetAndBadSeedOrFixedJointAreInvalid) {
  const ArmModel arm = left_arm();
  const IkSolver ik(arm);
  Pose nan_pose = Pose::Identity();
  nan_pose.translation().x() = std::nan("");
  EXPECT_EQ(ik.solve(nan_pose, Eigen::VectorXd::Zero(7)).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(ik.solve(Pose::Identity(), Eigen::VectorXd::Zero(6)).error().code,
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(ik.solve(Pose::Identity(), Eigen::VectorXd::Zero(7), FixedJoint{6, 9.0}).error().code,
            ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace ropewrap::planning
