#include "planning/spiral_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"

namespace ropewrap::planning {
namespace {

SpiralParams params() {
  SpiralParams p;
  p.radius_m = 0.021;
  p.lprime_m = 0.06;
  p.advance_m = 0.02;
  p.axial_origin_m = 0.005;
  return p;
}

TEST(SpiralPath, StartsHangingLBelowTheFrontTangentPoint) {
  const auto p = params();
  const Pose T = spiral_pose_in_rod(p, 0.0);
  EXPECT_NEAR(T.translation().x(), p.radius_m, 1e-12);
  EXPECT_NEAR(T.translation().z(), -(2 * kPi * p.radius_m + p.lprime_m), 1e-12);
  EXPECT_NEAR(T.translation().y(), 0.005, 1e-12);
  // rope direction points straight down
  EXPECT_TRUE(T.linear().col(0).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(SpiralPath, EndsLPrimeBelowAfterOneAdvance) {
  const auto p = params();
  const Pose T = spiral_pose_in_rod(p, 2 * kPi);
  EXPECT_NEAR(T.translation().x(), p.radius_m, 1e-12);
  EXPECT_NEAR(T.translation().z(), -p.lprime_m, 1e-12);
  EXPECT_NEAR(T.translation().y(), 0.005 + p.advance_m, 1e-12);
}

TEST(SpiralPath, MatchesThePaperEquationAtEveryAngle) {
  const auto p = params();
  for (double th = 0; th <= 2 * kPi; th += 0.1) {
    const double s = 2 * kPi * p.radius_m + p.lprime_m - th * p.radius_m;
    const Pose T = spiral_pose_in_rod(p, th);
    EXPECT_NEAR(T.translation().x(), p.radius_m * std::cos(th) - s * std::sin(th), 1e-12);
    EXPECT_NEAR(-T.translation().z(), p.radius_m * std::sin(th) + s * std::cos(th), 1e-12);
  }
}

TEST(SpiralPath, GripperTurnsByTheWrapAngleAboutTheRodAxis) {
  const auto p = params();
  const Eigen::Matrix3d R0 = spiral_pose_in_rod(p, 0).linear();
  for (double th : {0.5, 2.0, 4.0, 6.0}) {
    const Eigen::Matrix3d R = spiral_pose_in_rod(p, th).linear();
    // R = Ry(θ) R0: the start orientation turned by exactly θ about the rod axis
    const Eigen::Matrix3d expected =
        Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()).toRotationMatrix() * R0;
    EXPECT_TRUE(R.isApprox(expected, 1e-12)) << th;
  }
}

TEST(SpiralPath, RopeLeavesTheRodTangentially) {
  // the gripper lies on the tangent at B′: (position − B′) ∥ the rope direction, ⟂ the radius
  const auto p = params();
  for (double th : {0.3, 1.7, 3.1, 5.2}) {
    const Pose T = spiral_pose_in_rod(p, th);
    const Eigen::Vector3d b(
        p.radius_m * std::cos(th), T.translation().y(), -p.radius_m * std::sin(th));
    const Eigen::Vector3d dir = (T.translation() - b).normalized();
    EXPECT_NEAR(dir.dot(T.linear().col(0)), 1.0, 1e-9);
    EXPECT_NEAR(dir.dot(Eigen::Vector3d(b.x(), 0, b.z()).normalized()), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace ropewrap::planning
