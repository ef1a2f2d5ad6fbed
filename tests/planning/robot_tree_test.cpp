// The URDF tree: which links a set of joints moves, and the parent of a link.

#include "planning/robot_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "core/data_paths.hpp"

namespace ropewrap::planning {
namespace {

TEST(RobotTree, LeftArmJointsMoveTheLeftArmAndGripperOnly) {
  auto tree = RobotTree::load(data_path("robots/yumi/yumi.urdf").string());
  ASSERT_TRUE(tree.ok()) << tree.error().brief();
  const auto moved = tree->links_moved_by({"yumi_joint_1_l"});
  const auto has = [&](const std::string& l) {
    return std::find(moved.begin(), moved.end(), l) != moved.end();
  };
  EXPECT_TRUE(has("yumi_link_1_l"));
  EXPECT_TRUE(has("yumi_link_7_l"));
  EXPECT_TRUE(has("gripper_l_finger_r"));
  EXPECT_TRUE(has("gripper_l_rope"));
  EXPECT_FALSE(has("yumi_body"));
  EXPECT_FALSE(has("yumi_link_1_r"));
  EXPECT_EQ(tree->parent_link("yumi_link_1_l"), "yumi_body");
  EXPECT_EQ(tree->parent_link("world"), "");
}

TEST(RobotTree, LinkPosesFollowTheJointValues) {
  auto tree = RobotTree::load(data_path("robots/yumi/yumi.urdf").string());
  ASSERT_TRUE(tree.ok());
  // notes/yumi-model.md §8: left gripper_base at q = 0
  const auto poses = tree->link_poses({});
  EXPECT_LT(
      (poses.at("gripper_l_base").translation() - Eigen::Vector3d(0.5686, -0.0050, 0.5136)).norm(),
      2e-4);
}

TEST(RobotTree, PosingByIndexGivesThePosesPosingByNameDoes) {
  auto tree = RobotTree::load(data_path("robots/yumi/yumi.urdf").string());
  ASSERT_TRUE(tree.ok());
  const std::map<std::string, double> q{{"yumi_joint_1_l", 0.3},
                                        {"yumi_joint_4_l", -0.7},
                                        {"yumi_joint_2_r", 0.5},
                                        {"gripper_l_joint", 0.01}};
  std::vector<double> values(tree->joint_count(), 0.0);
  for (const auto& [name, value] : q) {
    const int j = tree->joint_index(name);
    ASSERT_GE(j, 0) << name;
    values[j] = value;
  }
  std::vector<Pose> by_index;
  tree->link_poses(values, by_index);
  const auto by_name = tree->link_poses(q);
  ASSERT_EQ(by_index.size(), by_name.size());
  for (const auto& [link, T] : by_name) {
    const int i = tree->link_index(link);
    ASSERT_GE(i, 0) << link;
    EXPECT_TRUE(by_index[i].isApprox(T, 1e-15)) << link;
  }
  EXPECT_TRUE(by_name.at("yumi_link_7_l").isApprox(by_index[tree->link_index("yumi_link_7_l")], 0));
  EXPECT_EQ(tree->joint_index("no_such_joint"), -1);
  EXPECT_EQ(tree->link_index("no_such_link"), -1);
}

TEST(RobotTree, MissingFileIsNamed) {
  auto tree = RobotTree::load("/nonexistent/robot.urdf");
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(tree.error().code, ErrorCode::kFileNotFound);
}

}  // namespace
}  // namespace ropewrap::planning
