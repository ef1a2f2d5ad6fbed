#include "core/pose.hpp"

#include <gtest/gtest.h>

#include "core/units.hpp"

namespace ropewrap {
namespace {

TEST(Pose, RpyFollowsUrdfFixedAxisOrder) {
  // roll 90° then yaw 90°: x -> y, y -> z, z -> x (the marker's orientation on the robot)
  const Eigen::Matrix3d R = rotation_from_rpy(Eigen::Vector3d(deg_to_rad(90), 0, deg_to_rad(90)));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(R.col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

TEST(Pose, LookAtGivesOpticalFrameWithZTowardTarget) {
  const Pose T = look_at({1.05, 0.02, 0.48}, {0.45, 0.02, 0.40});
  const Eigen::Vector3d target_in_camera = T.inverse() * Eigen::Vector3d(0.45, 0.02, 0.40);
  EXPECT_NEAR(target_in_camera.x(), 0, 1e-12);
  EXPECT_NEAR(target_in_camera.y(), 0, 1e-12);
  EXPECT_NEAR(target_in_camera.z(), std::hypot(0.6, 0.08), 1e-12);
  // camera facing the robot (looking along −x): image right is world +y, image down is −z
  EXPECT_NEAR(T.linear().col(0).y(), 1.0, 1e-12);
  EXPECT_LT(T.linear().col(1).z(), -0.9);
}

TEST(Pose, ComposesAsTransformOfFrames) {
  const Pose T_a_b = pose_from_xyz_rpy({1, 0, 0}, {0, 0, deg_to_rad(90)});
  const Pose T_b_c = pose_from_xyz_rpy({1, 0, 0}, {0, 0, 0});
  const Eigen::Vector3d p_a = (T_a_b * T_b_c).translation();
  EXPECT_TRUE(p_a.isApprox(Eigen::Vector3d(1, 1, 0), 1e-12));
}

}  // namespace
}  // namespace ropewrap
