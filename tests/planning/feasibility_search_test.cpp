// The L'/R search with IK, limits and collisions on the YuMi left arm.

#include "planning/feasibility_search.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "core/units.hpp"
#include "testing/yumi_arm_scene.hpp"

namespace ropewrap::planning {
namespace {

struct LeftArmScene : testing::YumiArmScene {
  LeftArmScene() : YumiArmScene("gripper_l_rope") {}
  const JointValues& right_arm_home() const { return home_joints; }
};

SpiralParams paper_start(double axial_origin) {
  SpiralParams s;
  s.radius_m = 1.5 * 0.021;
  s.lprime_m = 0.06;
  s.advance_m = 0.02;
  s.axial_origin_m = axial_origin;
  return s;
}

TEST(FeasibilitySearch, FindsACollisionFreeTimedSpiralWhenTheWristClearsTheRodsEnd) {
  LeftArmScene s;
  // a 120 mm rod whose +y end lies 10 mm beyond the wrap: the wrist passes beyond it
  const Pose rod = rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(
      s.tree, s.arm, s.right_arm_home(), {rod_body(rod, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok()) << cc.error().brief();
  auto f = find_feasible_spiral(s.ik, cc.value(), rod, 0.021, paper_start(0.03), s.home);
  ASSERT_TRUE(f.ok()) << f.error().brief();
  EXPECT_LE(f->spiral.radius_m, 0.0315 + 1e-9);
  EXPECT_GE(f->spiral.radius_m, 0.021 - 1e-9);
  EXPECT_GE(f->spiral.lprime_m, 0.02 - 1e-9);
  for (const auto& p : f->trajectory.points) {
    EXPECT_FALSE(cc->first_contact(p.q).has_value()) << p.time_s;
    EXPECT_TRUE(s.arm.within_limits(p.q, 1e-6)) << p.time_s;
  }
  EXPECT_EQ(f->trajectory.joint_names.front(), "yumi_joint_1_l");
}

// The radial feedback may ask for an R the arm cannot lay: with 6 mm of padding the gripper
// housing meets the 21 mm rod near θ = 355° at R = r. Without a ceiling the search fails there,
// with one it climbs back to the nearest feasible R above.
TEST(FeasibilitySearch, ClimbsBackAboveTheRequestedRadiusWhenNothingBelowIsFeasible) {
  LeftArmScene s;
  const Pose rod = rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(
      s.tree, s.arm, s.right_arm_home(), {rod_body(rod, 0.021, 0.12), table_body()}, 0.006);
  ASSERT_TRUE(cc.ok()) << cc.error().brief();
  SpiralParams at_r = paper_start(0.03);
  at_r.radius_m = 0.021;
  auto none = find_feasible_spiral(s.ik, cc.value(), rod, 0.021, at_r, s.home);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(none.error().message.find("R from 21 mm down to r):"), std::string::npos)
      << none.error().message;

  FeasibilityOptions climb;
  climb.radius_ceiling_m = 1.5 * 0.021;
  auto f = find_feasible_spiral(s.ik, cc.value(), rod, 0.021, at_r, s.home, climb);
  ASSERT_TRUE(f.ok()) << f.error().brief();
  EXPECT_GT(f->spiral.radius_m, 0.021);
  EXPECT_LE(f->spiral.radius_m, 0.021 + 0.005 + 1e-9);  // the nearest feasible R, a few mm above r
  ASSERT_FALSE(f->rejected.empty());
  EXPECT_EQ(f->rejected.front().rfind("R 21 mm, L' 60 mm: ", 0), 0u) << f->rejected.front();
  for (const auto& p : f->trajectory.points)
    EXPECT_FALSE(cc->first_contact(p.q).has_value()) << p.time_s;
}

// On a rod that extends under the wrist (280 mm centred at y = 0.02 m, the first scenario
// placement) the forearm (yumi_link_4_l) crosses it in the last quarter of every spiral of the
// search: the search says so, pair by pair.
TEST(FeasibilitySearch, ReportsEveryRejectedPairWithItsContact) {
  LeftArmScene s;
  const Pose rod = rod_frame({0.45, 0.02, 0.40}, Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(
      s.tree, s.arm, s.right_arm_home(), {rod_body(rod, 0.021, 0.28), table_body()});
  ASSERT_TRUE(cc.ok());
  auto f = find_feasible_spiral(s.ik, cc.value(), rod, 0.021, paper_start(-0.02), s.home);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(f.error().message.find("R 31.5 mm, L' 60 mm: yumi_link_4_l touches rod"),
            std::string::npos)
      << f.error().message;
  EXPECT_NE(f.error().message.find("R 21.5 mm, L' 20 mm:"), std::string::npos) << f.error().message;
}

// The padding keeps the robot that far from the rod; the rod itself is not grown. A 40 mm rod
// laid along the gripper housing's side face (70 mm wide along the rope, 93 mm deep), its axis
// along the housing's width, at clearance c from that face.
TEST(CollisionChecker, KeepsThePaddingAsTheClearanceFromTheRod) {
  LeftArmScene s;
  const Pose T_tip = s.arm.fk(s.home);  // gripper_l_rope: the housing's top face, rope along y
  const auto rod_at = [&](double clearance) {
    const double r = 0.02;
    const Eigen::Vector3d centre = T_tip * Eigen::Vector3d(0, -(0.035 + clearance + r), -0.0465);
    return rod_body(rod_frame(centre, T_tip.linear().col(0)), r, 0.04);
  };
  for (const auto& [clearance, touches] : {std::pair{0.0045, false}, std::pair{0.0015, true}}) {
    auto cc = CollisionChecker::create(s.tree, s.arm, s.right_arm_home(), {rod_at(clearance)});
    ASSERT_TRUE(cc.ok());
    const auto c = cc->first_contact_at_tip(T_tip);
    EXPECT_EQ(c.has_value(), touches) << "clearance " << clearance << ": " << c.value_or("free");
    if (c) {
      EXPECT_EQ(*c, "gripper_l_base touches rod");
    }
  }
}

TEST(CollisionChecker, HomeIsFreeAndTheShoulderMountIsAllowed) {
  LeftArmScene s;
  auto cc = CollisionChecker::create(s.tree, s.arm, s.right_arm_home(), {table_body()});
  ASSERT_TRUE(cc.ok());
  EXPECT_FALSE(cc->first_contact(s.home).has_value());
  const auto allowed = cc->allowed_pairs();
  EXPECT_NE(std::find(allowed.begin(),
                      allowed.end(),
                      std::make_pair(std::string("yumi_link_1_l"), std::string("yumi_body"))),
            allowed.end());
}

// The joint check and the tip-pose check (before IK, links rigid with the tip only) both see a
// gripper inside the rod; the tip-pose check sees nothing of the arm's other links, whose pose
// depends on the IK branch.
TEST(CollisionChecker, GripperInTheRodIsAContactForBothChecks) {
  LeftArmScene s;
  // put a rod exactly where the gripper is at home
  const Pose T_tip = s.arm.fk(s.home);
  const Pose rod = rod_frame(T_tip.translation(), Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(s.tree, s.arm, s.right_arm_home(), {rod_body(rod, 0.02, 0.2)});
  ASSERT_TRUE(cc.ok());
  for (const auto& c : {cc->first_contact(s.home), cc->first_contact_at_tip(T_tip)}) {
    ASSERT_TRUE(c.has_value());
    EXPECT_NE(c->find("touches rod"), std::string::npos) << *c;
  }
  Pose away = T_tip;
  away.translation().x() += 0.3;
  EXPECT_FALSE(cc->first_contact_at_tip(away).has_value());
}

TEST(CollisionChecker, TipPoseCheckLeavesOutTheForearm) {
  LeftArmScene s;
  JointValues q = s.home_joints;
  for (int i = 0; i < s.arm.dof(); ++i) q[s.arm.joint_names()[i]] = s.home[i];
  const Pose T_forearm = s.tree.link_poses(q).at("yumi_link_4_l");
  const Pose at_forearm = rod_frame(T_forearm.translation(), Eigen::Vector3d::UnitY());
  auto cc = CollisionChecker::create(
      s.tree, s.arm, s.right_arm_home(), {rod_body(at_forearm, 0.02, 0.05)});
  ASSERT_TRUE(cc.ok());
  const auto joint_check = cc->first_contact(s.home);
  ASSERT_TRUE(joint_check.has_value());
  EXPECT_NE(joint_check->find("touches rod"), std::string::npos) << *joint_check;
  EXPECT_FALSE(cc->first_contact_at_tip(s.arm.fk(s.home)).has_value());
}

}  // namespace
}  // namespace ropewrap::planning
