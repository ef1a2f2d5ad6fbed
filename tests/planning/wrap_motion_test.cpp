// One wrap's whole left-arm motion around a feasible spiral.

#include "planning/wrap_motion.hpp"

#include <gtest/gtest.h>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"

namespace ropewrap::planning {
namespace {

TEST(WrapMotion, SegmentsJoinUpAreCollisionFreeAndCommandTheGripper) {
  const auto urdf = data_path("robots/yumi/yumi.urdf");
  const ArmModel arm = ArmModel::load(urdf, {"world", "gripper_l_rope"}).value();
  const RobotTree tree = RobotTree::load(urdf.string()).value();
  IkOptions io;
  io.timeout_s = 0.02;
  const IkSolver ik(arm, io);
  const Pose rod = rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY());  // wrist clears the rod's end
  const auto home_joints = load_joint_values(data_path("robots/yumi/home.yaml")).value();  // right arm stays
  auto cc = CollisionChecker::create(tree, arm, home_joints, {rod_body(rod, 0.021, 0.12), table_body()});
  ASSERT_TRUE(cc.ok());
  const Eigen::VectorXd home = select_joints(home_joints, arm.joint_names()).value();
  SpiralParams start;
  start.radius_m = 0.0315;
  start.advance_m = 0.02;
  start.axial_origin_m = 0.03;
  const auto grasp_at = [&](const SpiralParams& s) { return geometric_grasp_point(rod, 0.021, 0.007, s); };
  auto m = plan_wrap_motion(ik, cc.value(), rod, 0.021, start, home, grasp_at);
  ASSERT_TRUE(m.ok()) << m.error().brief();
  const Eigen::Vector3d grasp = grasp_at(m->spiral.spiral);
  // R = 1.5 r puts the grasp point (L = 258 mm under the rod) out of reach: the pick rejects it
  ASSERT_FALSE(m->spiral.rejected.empty());
  EXPECT_NE(m->spiral.rejected.front().find("R 31.5 mm, L' 60 mm: "), std::string::npos) << m->spiral.rejected.front();
  EXPECT_LT(m->spiral.spiral.radius_m, 0.0315);
  std::vector<std::string> segments;
  for (const auto& s : m->segments) segments.push_back(s.name);
  EXPECT_EQ(segments, (std::vector<std::string>{"approach", "pick", "connect", "spiral", "release", "withdraw", "align", "home"}));
  EXPECT_EQ(m->segments[1].after, GripperCommand::kClose);
  EXPECT_EQ(m->segments[4].after, GripperCommand::kOpen);
  EXPECT_LT((m->segments.front().trajectory.points.front().q - home).norm(), 1e-9);
  for (std::size_t i = 1; i < m->segments.size(); ++i) {
    const auto& a = m->segments[i - 1].trajectory.points.back().q;
    const auto& b = m->segments[i].trajectory.points.front().q;
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-3) << m->segments[i - 1].name << " -> " << m->segments[i].name;
  }
  for (const auto& s : m->segments) {
    for (const auto& p : s.trajectory.points) EXPECT_FALSE(cc->first_contact(p.q).has_value()) << s.name;
  }
  // the grasp pose puts the rope point on the grasp point
  const Pose at_grasp = arm.fk(m->segments[1].trajectory.points.back().q);
  EXPECT_LT((at_grasp.translation() - grasp).norm(), 1e-4);
  EXPECT_GT(m->duration_s(), m->segments[3].trajectory.duration_s());
}

}  // namespace
}  // namespace ropewrap::planning
