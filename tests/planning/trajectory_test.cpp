// Time parameterisation through IK knots: limits, smooth start and end, exact end points.

#include "planning/trajectory.hpp"

#include <gtest/gtest.h>

#include <random>

namespace ropewrap::planning {
namespace {

const std::vector<std::string> kNames{"a", "b", "c"};

std::vector<Eigen::VectorXd> wiggly_knots() {
  std::vector<Eigen::VectorXd> k;
  for (int i = 0; i < 30; ++i) {
    Eigen::VectorXd q(3);
    q << std::sin(0.3 * i), 0.5 * std::cos(0.2 * i), 0.05 * i;
    k.push_back(q);
  }
  return k;
}

TEST(Trajectory, VelocityAndAccelerationStayInsideTheScaledLimits) {
  const Eigen::Vector3d vmax(3.14, 3.14, 6.98);
  TimingOptions o;
  o.speed_scale = 0.5;
  o.max_acceleration_rad_s2 = 6;
  auto t = time_parameterise(kNames, wiggly_knots(), vmax, o);
  ASSERT_TRUE(t.ok()) << t.error().brief();
  for (const auto& p : t->points) {
    EXPECT_TRUE((p.qd.array().abs() <= 0.5 * vmax.array() + 1e-6).all()) << p.time_s;
    EXPECT_TRUE((p.qdd.array().abs() <= 3.0 + 1e-6).all()) << p.time_s << " " << p.qdd.transpose();
  }
  // and the limit is reached somewhere: the duration is the shortest
  double peak = 0;
  for (const auto& p : t->points) {
    peak = std::max(peak, (p.qd.array().abs() / (0.5 * vmax.array())).maxCoeff());
    peak = std::max(peak, p.qdd.cwiseAbs().maxCoeff() / 3.0);
  }
  EXPECT_GT(peak, 0.9);  // 2 % duration margin and 20 ms sampling keep it a little below 1
}

TEST(Trajectory, StartsAndEndsAtRestOnTheKnotsWithIncreasingTimes) {
  const auto knots = wiggly_knots();
  auto t = time_parameterise(kNames, knots, Eigen::Vector3d(1, 1, 1));
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->points.front().time_s, 0.0);
  EXPECT_EQ(t->points.front().q, knots.front());
  EXPECT_EQ(t->points.back().q, knots.back());
  EXPECT_LT(t->points.front().qd.norm(), 1e-12);  // no step at the start
  EXPECT_LT(t->points.back().qd.norm(), 1e-9);
  for (std::size_t i = 1; i < t->points.size(); ++i)
    EXPECT_GT(t->points[i].time_s, t->points[i - 1].time_s);
  // every knot lies on the trajectory (within the spacing of its points)
  for (const auto& k : knots) {
    double nearest = 1e9;
    for (const auto& p : t->points) nearest = std::min(nearest, (p.q - k).norm());
    EXPECT_LT(nearest, 0.02);
  }
}

TEST(Trajectory, TwoKnotsMoveAtTheLimitNotInstantly) {
  const Eigen::Vector3d a(0, 0, 0), b(1.0, -0.5, 0.2);
  TimingOptions o;
  o.speed_scale = 0.5;
  auto t = time_parameterise(kNames, {a, b}, Eigen::Vector3d(1, 1, 1), o);
  ASSERT_TRUE(t.ok());
  // quintic time scaling peaks at 1.875 / T of the 1 rad move: T >= 1.875 / 0.5
  EXPECT_GT(t->duration_s(), 1.875 / 0.5 * 0.99);
  EXPECT_LT(t->duration_s(), 1.875 / 0.5 * 1.1);
  const auto& mid = t->points[t->points.size() / 2];
  EXPECT_NEAR((mid.q - 0.5 * (a + b)).norm(), 0, 0.02);  // a straight line in joint space
}

TEST(Trajectory, CheckedPointsAreNoFartherApartThanTheStep) {
  auto t = time_parameterise(kNames, wiggly_knots(), Eigen::Vector3d(1, 1, 1));
  ASSERT_TRUE(t.ok());
  const auto idx = points_to_check(t.value(), 0.05);
  ASSERT_GE(idx.size(), 2u);
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx.back(), t->points.size() - 1);
  EXPECT_LT(idx.size(), t->points.size());
  for (std::size_t k = 1; k < idx.size(); ++k) {
    // the picked point is the first beyond the step, so the previous one was within it
    const auto& before = t->points[idx[k] - 1].q;
    EXPECT_LE((before - t->points[idx[k - 1]].q).cwiseAbs().maxCoeff(), 0.05 + 1e-12);
  }
}

TEST(Trajectory, PositionAtMeetsThePointsAndFollowsTheMotionBetweenThem) {
  TimingOptions coarse;
  coarse.sample_dt_s = 0.08;
  TimingOptions fine;
  fine.sample_dt_s = 0.002;
  const Eigen::Vector3d vmax(3.14, 3.14, 6.98);
  auto a = time_parameterise(kNames, wiggly_knots(), vmax, coarse);
  auto b = time_parameterise(kNames, wiggly_knots(), vmax, fine);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_NEAR(a->duration_s(), b->duration_s(), 1e-9);
  for (const auto& p : a->points)
    EXPECT_LT((position_at(a.value(), p.time_s) - p.q).norm(), 1e-12) << p.time_s;
  // between the coarse points, the Hermite curve stays on the finely sampled trajectory
  double worst = 0;
  for (const auto& p : b->points)
    worst = std::max(worst, (position_at(a.value(), p.time_s) - p.q).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 2e-4);
  // outside the span it holds the end points
  EXPECT_EQ(position_at(a.value(), -1.0), a->points.front().q);
  EXPECT_EQ(position_at(a.value(), a->duration_s() + 1.0), a->points.back().q);
}

TEST(Trajectory, ReversedRunsThePathBackwardsInTheSameTime) {
  const Eigen::Vector3d vmax(3.14, 3.14, 6.98);
  auto t = time_parameterise(kNames, wiggly_knots(), vmax);
  ASSERT_TRUE(t.ok());
  const JointTrajectory r = reversed(t.value());
  EXPECT_EQ(r.joint_names, t->joint_names);
  ASSERT_EQ(r.points.size(), t->points.size());
  EXPECT_EQ(r.points.front().time_s, 0.0);
  EXPECT_NEAR(r.duration_s(), t->duration_s(), 1e-12);
  EXPECT_EQ(r.points.front().q, t->points.back().q);
  EXPECT_EQ(r.points.back().q, t->points.front().q);
  for (double s : {0.1, 0.37, 0.5, 0.81}) {
    const double at = s * t->duration_s();
    EXPECT_LT((position_at(r, at) - position_at(t.value(), t->duration_s() - at)).norm(), 1e-9)
        << s;
  }
  const std::size_t mid = t->points.size() / 3;
  const TrajectoryPoint& f = t->points[mid];
  const TrajectoryPoint& b = r.points[r.points.size() - 1 - mid];
  EXPECT_EQ(b.qd, -f.qd);
  EXPECT_EQ(b.qdd, f.qdd);
}

TEST(Trajectory, BadInputIsRejected) {
  EXPECT_FALSE(time_parameterise(kNames, {Eigen::Vector3d::Zero()}, Eigen::Vector3d::Ones()).ok());
  EXPECT_FALSE(time_parameterise(kNames, wiggly_knots(), Eigen::Vector3d(1, 0, 1)).ok());
  auto k = wiggly_knots();
  k[3][1] = std::nan("");
  EXPECT_FALSE(time_parameterise(kNames, k, Eigen::Vector3d::Ones()).ok());
  TimingOptions o;
  o.speed_scale = 1.5;
  EXPECT_FALSE(time_parameterise(kNames, wiggly_knots(), Eigen::Vector3d::Ones(), o).ok());
}

}  // namespace
}  // namespace ropewrap::planning
