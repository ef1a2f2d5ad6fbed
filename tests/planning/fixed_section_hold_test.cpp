// The right arm's grasp of the fixed section below the rod, behind it.

#include "planning/fixed_section_hold.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "planning/wrap_path.hpp"
#include "planning/wrap_planner.hpp"
#include "testing/yumi_arm_scene.hpp"

namespace ropewrap::planning {
namespace {

// the paper scenarios' rod: 120 mm, centre (0.45, -0.04, 0.40); the fixed section 65 mm from its
// free end
const Pose kRod = rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY());
constexpr double kAxial = -0.005;

struct RightArmScene : testing::YumiArmScene {
  RightArmScene() : YumiArmScene("gripper_r_tip") {}
};

// The right arm beside the paper rod (r 21 mm) over the table, and its hold of a 7 mm rope's
// section there from home.
struct PaperRodHold : RightArmScene {
  Result<CollisionChecker> cc =
      CollisionChecker::create(tree, arm, home_joints, {rod_body(kRod, 0.021, 0.12), table_body()});
  Result<FixedSectionHold> plan(const HoldOptions& o = {}) const {
    if (!cc) return cc.error();
    return plan_fixed_section_hold(ik, cc.value(), kRod, 0.021, 0.007, kAxial, home, o);
  }
};

TEST(FixedSectionHold, TheRightArmReachesTheSectionBehindTheRodWithoutContact) {
  PaperRodHold s;
  ASSERT_TRUE(s.cc.ok()) << s.cc.error().brief();
  auto h = s.plan();
  ASSERT_TRUE(h.ok()) << h.error().brief();
  // the finger tips at the section: behind the rod, tangent, l_gp below its lower edge
  const Eigen::Vector3d want =
      kRod * Eigen::Vector3d(-(0.021 + 0.0035), kAxial, -(0.021 + HoldOptions{}.below_rod_m));
  EXPECT_LT((s.arm.fk(h->pick.points.back().q).translation() - want).norm(), 1e-4);
  // the rope runs vertically between the fingers
  EXPECT_GT(std::abs(s.arm.fk(h->pick.points.back().q).linear().col(1).z()), 0.999);
  EXPECT_LT((h->approach.points.front().q - s.home).norm(), 1e-9);
  EXPECT_LT((h->approach.points.back().q - h->pick.points.front().q).cwiseAbs().maxCoeff(), 1e-9);
  for (const auto* t : {&h->approach, &h->pick}) {
    for (const auto& p : t->points) {
      EXPECT_FALSE(s.cc->first_contact(p.q).has_value()) << p.time_s;
      EXPECT_TRUE(s.arm.within_limits(p.q, 1e-6)) << p.time_s;
    }
  }
  EXPECT_EQ(h->pick.joint_names.front(), "yumi_joint_1_r");
}

TEST(FixedSectionHold, ThePapersThirteenMillimetresAlsoPlan) {
  PaperRodHold s;
  ASSERT_TRUE(s.cc.ok());
  HoldOptions o;
  o.below_rod_m = 0.013;
  auto h = s.plan(o);
  ASSERT_TRUE(h.ok()) << h.error().brief();
  EXPECT_NEAR(s.arm.fk(h->pick.points.back().q).translation().z(), 0.40 - 0.021 - 0.013, 1e-4);
}

// HoldOptions::along_rod_m takes the grasp along the rod away from the wrap zone (rod-frame −y)
TEST(FixedSectionHold, TheGraspMovesAlongTheRodAwayFromTheWrapZone) {
  PaperRodHold s;
  ASSERT_TRUE(s.cc.ok());
  HoldOptions o;
  o.along_rod_m = 0.03;
  auto h = s.plan(o);
  ASSERT_TRUE(h.ok()) << h.error().brief();
  const Eigen::Vector3d want =
      kRod * Eigen::Vector3d(-(0.021 + 0.0035), kAxial - 0.03, -(0.021 + o.below_rod_m));
  EXPECT_LT((s.arm.fk(h->pick.points.back().q).translation() - want).norm(), 1e-4);
}

// Why the session holds 30 mm along the rod: the paracord's advances go negative (−17 to −30 mm
// in its sessions), and its spiral then runs toward the section. Held straight below it, the
// left gripper meets the right arm for every (R, L′) at a = −20 mm; 30 mm along, that spiral
// plans (the paracord on the paper scenarios' rod, one pre-wrap, B 2 mm before the rod's middle).
TEST(FixedSectionHold, HeldAlongTheRodTheLeftArmsSpiralPlansAtANegativeAdvance) {
  const double r = 0.021, d = 0.0032, b = -0.002;
  const auto plan_at = [&](double along_rod_m) -> Status {
    WrapPlannerOptions o;
    o.hold.along_rod_m = along_rod_m;
    o.feasibility.radius_ceiling_m = 1.5 * r;
    auto planner = WrapPlanner::create(data_path("robots/yumi/yumi.urdf"),
                                       data_path("robots/yumi/home.yaml"),
                                       {{0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY(), r, 0.12},
                                       o);
    if (!planner) return planner.error();
    auto hold = planner->hold_fixed_section(d, fixed_section_axial_m(b, d, 1));
    if (!hold) return hold.error();
    SpiralParams start;
    start.radius_m = 1.5 * r;
    start.lprime_m = 0.06;
    start.advance_m = -0.020;
    start.axial_origin_m = b;
    auto motion = planner->plan(start, [&](const SpiralParams& q) {
      return geometric_grasp_point(planner->T_world_rod(), r, d, q);
    });
    if (!motion) return motion.error();
    return {};
  };
  const Status below = plan_at(0.0);
  ASSERT_FALSE(below.ok());
  EXPECT_EQ(below.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(below.error().message.find("gripper_r_"), std::string::npos) << below.error().message;
  const Status along = plan_at(0.03);
  EXPECT_TRUE(along.ok()) << along.error().brief();
}

TEST(FixedSectionHold, ASectionInsideTheTableIsRefusedWithEveryDirectionsReason) {
  RightArmScene s;
  const Pose low = rod_frame({0.45, -0.04, 0.03}, Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(
      s.tree, s.arm, s.home_joints, {rod_body(low, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok());
  HoldOptions o;
  o.yaw_deg = {0, 20};
  auto h = plan_fixed_section_hold(s.ik, cc.value(), low, 0.021, 0.007, kAxial, s.home, o);
  ASSERT_FALSE(h.ok());
  EXPECT_EQ(h.error().code, ErrorCode::kUnreachable);
  for (const char* dir : {"yaw 0 deg, rope up",
                          "yaw 0 deg, rope down",
                          "yaw 20 deg, rope up",
                          "yaw 20 deg, rope down"}) {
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
