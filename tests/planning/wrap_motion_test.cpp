// One wrap's whole left-arm motion around a feasible spiral.

#include "planning/wrap_motion.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::planning {
namespace {

// The paper scenarios' rod (its free end beyond the wrist's path), the right arm at home, a
// spiral search from R = 1.5 r: planned once for every test (built in place: the collision
// checker refers to the tree and the arm).
struct PlannedWrap {
  PlannedWrap()
      : arm(ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "gripper_l_rope"}).value()),
        tree(RobotTree::load(data_path("robots/yumi/yumi.urdf").string()).value()) {
    const IkSolver ik(arm, WrapPlannerOptions{}.ik);  // the planner's IK budget
    const auto home_joints = load_joint_values(data_path("robots/yumi/home.yaml")).value();  // right arm stays
    cc = CollisionChecker::create(tree, arm, home_joints, {rod_body(rod, 0.021, 0.12), table_body()}).value();
    home = select_joints(home_joints, arm.joint_names()).value();
    SpiralParams start;
    start.radius_m = 0.0315;
    start.advance_m = 0.02;
    start.axial_origin_m = 0.03;
    motion = plan_wrap_motion(ik, *cc, rod, 0.021, start, home, [this](const SpiralParams& s) { return grasp_at(s); });
  }
  Eigen::Vector3d grasp_at(const SpiralParams& s) const { return geometric_grasp_point(rod, 0.021, 0.007, s); }

  ArmModel arm;
  RobotTree tree;
  Pose rod{rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY())};
  std::optional<CollisionChecker> cc;
  Eigen::VectorXd home;
  Result<WrapMotion> motion{make_error(ErrorCode::kInvalidArgument, "not planned")};
};

const PlannedWrap& planned() {
  static const PlannedWrap p;
  return p;
}

TEST(WrapMotion, SegmentsJoinUpAreCollisionFreeAndCommandTheGripper) {
  const PlannedWrap& w = planned();
  const auto& m = w.motion;
  ASSERT_TRUE(m.ok()) << m.error().brief();
  const Eigen::Vector3d grasp = w.grasp_at(m->spiral.spiral);
  // R = 1.5 r puts the grasp point (L = 258 mm under the rod) out of reach: the pick rejects it
  ASSERT_FALSE(m->spiral.rejected.empty());
  EXPECT_NE(m->spiral.rejected.front().find("R 31.5 mm, L' 60 mm: "), std::string::npos) << m->spiral.rejected.front();
  EXPECT_LT(m->spiral.spiral.radius_m, 0.0315);
  std::vector<std::string> segments;
  for (const auto& s : m->segments) segments.push_back(s.name);
  EXPECT_EQ(segments, (std::vector<std::string>{"approach", "pick", "connect", "spiral", "release", "withdraw", "align", "home"}));
  EXPECT_EQ(m->segments[1].after, GripperCommand::kClose);
  EXPECT_EQ(m->segments[4].after, GripperCommand::kOpen);
  EXPECT_LT((m->segments.front().trajectory.points.front().q - w.home).norm(), 1e-9);
  for (std::size_t i = 1; i < m->segments.size(); ++i) {
    const auto& a = m->segments[i - 1].trajectory.points.back().q;
    const auto& b = m->segments[i].trajectory.points.front().q;
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-3) << m->segments[i - 1].name << " -> " << m->segments[i].name;
  }
  for (const auto& s : m->segments) {
    for (const auto& p : s.trajectory.points) EXPECT_FALSE(w.cc->first_contact(p.q).has_value()) << s.name;
  }
  // the grasp pose puts the rope point on the grasp point
  const Pose at_grasp = w.arm.fk(m->segments[1].trajectory.points.back().q);
  EXPECT_LT((at_grasp.translation() - grasp).norm(), 1e-4);
  EXPECT_GT(m->duration_s(), m->segments[3].trajectory.duration_s());
}

// For a wrap whose rope left the gripper in the spiral: home from where the withdrawal ends,
// without the alignment push, collision-free and shorter than the planned way home through it.
TEST(WrapMotion, AWayHomeFromTheWithdrawalSkipsTheAlignment) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  ASSERT_TRUE(w.motion->home_after_withdraw.has_value());
  const JointTrajectory& home = *w.motion->home_after_withdraw;
  ASSERT_EQ(w.motion->segments[5].name, "withdraw");
  EXPECT_LT((home.points.front().q - w.motion->segments[5].trajectory.points.back().q).norm(), 1e-9);
  EXPECT_LT((home.points.back().q - w.home).norm(), 1e-9);
  for (const auto& p : home.points) EXPECT_FALSE(w.cc->first_contact(p.q).has_value());
  EXPECT_LT(home.duration_s(),
            w.motion->segments[6].trajectory.duration_s() + w.motion->segments[7].trajectory.duration_s());
}

// For a rope that leaves the gripper part-way through the spiral: every spiral_exit_every_s a
// way home from the spiral's configuration at that time, collision-free; none where the straight
// way home (a line in joint space) would meet something.
TEST(WrapMotion, TheSpiralsExitsLeadHomeFromWhereTheSpiralIsAtTheirTimes) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  const JointTrajectory& spiral = w.motion->spiral.trajectory;
  const auto& exits = w.motion->spiral_exits;
  ASSERT_FALSE(exits.empty());
  EXPECT_DOUBLE_EQ(w.motion->exit_braking_s, AuxOptions{}.exit_braking_s);
  const double every = AuxOptions{}.spiral_exit_every_s;
  std::size_t next = 0;
  for (int k = 1; every * k < spiral.duration_s(); ++k) {
    const double t = every * k;
    const Eigen::VectorXd q = position_at(spiral, t);
    if (next < exits.size() && std::abs(exits[next].time_s - t) < 1e-9) {
      const JointTrajectory& home = exits[next++].home;
      EXPECT_LT((home.points.front().q - q).norm(), 1e-9) << t;
      EXPECT_LT((home.points.back().q - w.home).norm(), 1e-9) << t;
      for (const auto& p : home.points) EXPECT_FALSE(w.cc->first_contact(p.q).has_value()) << t;
      continue;
    }
    bool meets = false;
    for (int i = 0; i <= 200 && !meets; ++i) meets = w.cc->first_contact(q + (w.home - q) * (i / 200.0)).has_value();
    EXPECT_TRUE(meets) << "no exit at t = " << t << " s, yet its way home is free";
  }
  EXPECT_EQ(next, exits.size()) << "exits off the grid or out of order";
}

TEST(WrapMotion, TheAlignmentPushComesToRestWhereItTurnsBack) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  ASSERT_EQ(w.motion->segments[6].name, "align");
  const JointTrajectory& align = w.motion->segments[6].trajectory;
  // the push end is the sample nearest the rod's front (smallest rod-frame x)
  std::size_t end = 0;
  double x_min = 1e9;
  for (std::size_t i = 0; i < align.points.size(); ++i) {
    const double x = (w.rod.inverse() * w.arm.fk(align.points[i].q)).translation().x();
    if (x < x_min) x_min = x, end = i;
  }
  EXPECT_NEAR(x_min, 0.021, 0.002);  // AuxOptions: the push ends under the rod's front face
  ASSERT_GT(end, 0u);
  ASSERT_LT(end + 1, align.points.size());
  EXPECT_LT(align.points[end].qd.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(align.points[end].qdd.cwiseAbs().maxCoeff(), 1e-9);
  // at rest where the path turns, not swinging through it: one spline through the reversal
  // timed this 0.15 m out-and-back path at 8.8 s
  EXPECT_LT(align.duration_s(), 4.0);
}

}  // namespace
}  // namespace ropewrap::planning
