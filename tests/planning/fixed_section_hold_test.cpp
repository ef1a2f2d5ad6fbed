// The right arm's grasp of the fixed section below the rod, behind it.

#include "planning/fixed_section_hold.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "planning/wrap_path.hpp"
#include "testing/yumi_arm_scene.hpp"

namespace ropewrap::planning {
namespace {

struct RightArmScene : testing::YumiArmScene {
  RightArmScene() : YumiArmScene("gripper_r_tip") {}
};

// the paper scenarios' rod: 120 mm, centre (0.45, -0.04, 0.40); the fixed section 65 mm from its free end
const Pose kRod = rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY());
constexpr double kAxial = -0.005;

TEST(FixedSectionHold, TheRightArmReachesTheSectionBehindTheRodWithoutContact) {
  RightArmScene s;
  auto cc = CollisionChecker::create(s.tree, s.arm, s.home_joints, {rod_body(kRod, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok()) << cc.error().brief();
  auto h = plan_fixed_section_hold(s.ik, cc.value(), kRod, 0.021, 0.007, kAxial, s.home);
  ASSERT_TRUE(h.ok()) << h.error().brief();
  // the finger tips at the section: behind the rod, tangent, l_gp below its lower edge
  const Eigen::Vector3d want = kRod * Eigen::Vector3d(-(0.021 + 0.0035), kAxial, -(0.021 + HoldOptions{}.below_rod_m));
  EXPECT_LT((s.arm.fk(h->pick.points.back().q).translation() - want).norm(), 1e-4);
  // the rope runs vertically between the fingers
  EXPECT_GT(std::abs(s.arm.fk(h->pick.points.back().q).linear().col(1).z()), 0.999);
  EXPECT_LT((h->approach.points.front().q - s.home).norm(), 1e-9);
  EXPECT_LT((h->approach.points.back().q - h->pick.points.front().q).cwiseAbs().maxCoeff(), 1e-9);
  for (const auto* t : {&h->approach, &h->pick}) {
    for (const auto& p : t->points) {
      EXPECT_FALSE(cc->first_contact(p.q).has_value()) << p.time_s;
      EXPECT_TRUE(s.arm.within_limits(p.q, 1e-6)) << p.time_s;
    }
  }
  EXPECT_EQ(h->pick.joint_names.front(), "yumi_joint_1_r");
}

TEST(FixedSectionHold, ThePapersThirteenMillimetresAlsoPlan) {
  RightArmScene s;
  auto cc = CollisionChecker::create(s.tree, s.arm, s.home_joints, {rod_body(kRod, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok());
  HoldOptions o;
  o.below_rod_m = 0.013;
  auto h = plan_fixed_section_hold(s.ik, cc.value(), kRod, 0.021, 0.007, kAxial, s.home, o);
  ASSERT_TRUE(h.ok()) << h.error().brief();
  EXPECT_NEAR(s.arm.fk(h->pick.points.back().q).translation().z(), 0.40 - 0.021 - 0.013, 1e-4);
}

// HoldOptions::along_rod_m takes the grasp along the rod away from the wrap zone (rod-frame −y)
TEST(FixedSectionHold, TheGraspMovesAlongTheRodAwayFromTheWrapZone) {
  RightArmScene s;
  auto cc = CollisionChecker::create(s.tree, s.arm, s.home_joints, {rod_body(kRod, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok());
  HoldOptions o;
  o.along_rod_m = 0.03;
  auto h = plan_fixed_section_hold(s.ik, cc.value(), kRod, 0.021, 0.007, kAxial, s.home, o);
  ASSERT_TRUE(h.ok()) << h.error().brief();
  const Eigen::Vector3d want = kRod * Eigen::Vector3d(-(0.021 + 0.0035), kAxial - 0.03, -(0.021 + o.below_rod_m));
  EXPECT_LT((s.arm.fk(h->pick.points.back().q).translation() - want).norm(), 1e-4);
}

TEST(FixedSectionHold, ASectionInsideTheTableIsRefusedWithEveryDirectionsReason) {
  RightArmScene s;
  const Pose low = rod_frame({0.45, -0.04, 0.03}, Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(s.tree, s.arm, s.home_joints, {rod_body(low, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok());
  HoldOptions o;
  o.yaw_deg = {0, 20};
  auto h = plan_fixed_section_hold(s.ik, cc.value(), low, 0.021, 0.007, kAxial, s.home, o);
  ASSERT_FALSE(h.ok());
  EXPECT_EQ(h.error().code, ErrorCode::kUnreachable);
  for (const char* dir : {"yaw 0 deg, rope up", "yaw 0 deg, rope down", "yaw 20 deg, rope up", "yaw 20 deg, rope down"}) {
    EXPECT_NE(h.error().message.find(dir), std::string::npos) << h.error().message;
  }
}

TEST(FixedSectionHold, NonFiniteInputIsRejected) {
  RightArmScene s;
  auto cc = CollisionChecker::create(s.tree, s.arm, s.home_joints, {table_body()});
  ASSERT_TRUE(cc.ok());
  Pose bad = kRod;
  bad.translation().x() = std::nan("");
  auto h = plan_fixed_section_hold(s.ik, cc.value(), bad, 0.021, 0.007, kAxial, s.home);
  ASSERT_FALSE(h.ok());
  EXPECT_EQ(h.error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace ropewrap::planning
