// One wrap's whole left-arm motion around a feasible spiral.

#include "planning/wrap_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::planning {
namespace {

// The paper scenarios' rod (its free end beyond the wrist's path), the right arm at home, a
// spiral search from R (1.5 r by default) and advance a: planned once per test binary (built in
// place: the collision checker refers to the tree and the arm).
struct PlannedWrap {
  explicit PlannedWrap(double radius_m = 0.0315, double advance_m = 0.02)
      : arm(ArmModel::load(data_path("robots/yumi/yumi.urdf"), {"world", "gripper_l_rope"})
                .value()),
        tree(RobotTree::load(data_path("robots/yumi/yumi.urdf").string()).value()) {
    ik.emplace(arm, WrapPlannerOptions{}.ik);  // the planner's IK budget
    const auto home_joints =
        load_joint_values(data_path("robots/yumi/home.yaml")).value();  // right arm stays
    cc =
        CollisionChecker::create(tree, arm, home_joints, {rod_body(rod, 0.021, 0.12), table_body()})
            .value();
    home = select_joints(home_joints, arm.joint_names()).value();
    SpiralParams start;
    start.radius_m = radius_m;
    start.advance_m = advance_m;
    start.axial_origin_m = 0.03;
    motion = plan_wrap_motion(
        *ik, *cc, rod, 0.021, start, home, [this](const SpiralParams& s) { return grasp_at(s); });
  }
  Eigen::Vector3d grasp_at(const SpiralParams& s) const {
    return geometric_grasp_point(rod, 0.021, 0.007, s);
  }

  ArmModel arm;
  RobotTree tree;
  Pose rod{rod_frame({0.45, -0.04, 0.40}, Eigen::Vector3d::UnitY())};
  std::optional<IkSolver> ik;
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
  EXPECT_NE(m->spiral.rejected.front().find("R 31.5 mm, L' 60 mm: "), std::string::npos)
      << m->spiral.rejected.front();
  EXPECT_LT(m->spiral.spiral.radius_m, 0.0315);
  std::vector<std::string> segments;
  for (const auto& s : m->segments) segments.push_back(s.name);
  EXPECT_EQ(segments,
            (std::vector<std::string>{
                "approach", "pick", "connect", "spiral", "release", "withdraw", "align", "home"}));
  EXPECT_EQ(m->segments[1].after, GripperCommand::kClose);
  EXPECT_EQ(m->segments[4].after, GripperCommand::kOpen);
  EXPECT_LT((m->segments.front().trajectory.points.front().q - w.home).norm(), 1e-9);
  for (std::size_t i = 1; i < m->segments.size(); ++i) {
    const auto& a = m->segments[i - 1].trajectory.points.back().q;
    const auto& b = m->segments[i].trajectory.points.front().q;
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-3)
        << m->segments[i - 1].name << " -> " << m->segments[i].name;
  }
  for (const auto& s : m->segments) {
    for (const auto& p : s.trajectory.points)
      EXPECT_FALSE(w.cc->first_contact(p.q).has_value()) << s.name;
  }
  // the grasp pose puts the rope point on the grasp point
  const Pose at_grasp = w.arm.fk(m->segments[1].trajectory.points.back().q);
  EXPECT_LT((at_grasp.translation() - grasp).norm(), 1e-4);
  EXPECT_GT(m->duration_s(), m->segments[3].trajectory.duration_s());
}

// The empty gripper's moves away from the rope (the approach to the pick's entry, the way home
// after a lost rope) run up to the free-space limits (the URDF's velocities, 6 rad/s²), the
// moves that handle the rope at half of them, and so does the way home after the alignment push
// (the pushed section settles meanwhile): each one's largest joint speed or acceleration, as a
// fraction of its limit.
TEST(WrapMotion, FreeSpaceMovesRunAtTheFullLimitsAndTheOthersAtHalf) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  const FeasibilityOptions o;
  ASSERT_DOUBLE_EQ(o.free_space_timing.speed_scale, 1.0);
  ASSERT_DOUBLE_EQ(o.timing.speed_scale, 0.5);
  const Eigen::VectorXd vmax = w.arm.max_velocity();
  const auto peak = [&](const JointTrajectory& t) {
    double f = 0;
    for (const auto& p : t.points) {
      f = std::max({f,
                    p.qd.cwiseAbs().cwiseQuotient(vmax).maxCoeff(),
                    p.qdd.cwiseAbs().maxCoeff() / o.timing.max_acceleration_rad_s2});
    }
    return f;
  };
  for (const auto& s : w.motion->segments) {
    const bool free = s.name == "approach";
    const double f = peak(s.trajectory);
    EXPECT_LE(f, (free ? 1.0 : 0.5) + 1e-6) << s.name;
    EXPECT_GT(f, free ? 0.9 : 0.45) << s.name;  // each as fast as its limit lets it
  }
  ASSERT_TRUE(w.motion->home_after_withdraw.has_value());
  EXPECT_GT(peak(*w.motion->home_after_withdraw), 0.9);
}

// For a wrap whose rope left the gripper in the spiral: home from where the withdrawal ends,
// without the alignment push, collision-free and shorter than the planned way home through it.
TEST(WrapMotion, AWayHomeFromTheWithdrawalSkipsTheAlignment) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  ASSERT_TRUE(w.motion->home_after_withdraw.has_value());
  const JointTrajectory& home = *w.motion->home_after_withdraw;
  ASSERT_EQ(w.motion->segments[5].name, "withdraw");
  EXPECT_LT((home.points.front().q - w.motion->segments[5].trajectory.points.back().q).norm(),
            1e-9);
  EXPECT_LT((home.points.back().q - w.home).norm(), 1e-9);
  for (const auto& p : home.points) EXPECT_FALSE(w.cc->first_contact(p.q).has_value());
  EXPECT_LT(home.duration_s(),
            w.motion->segments[6].trajectory.duration_s() +
                w.motion->segments[7].trajectory.duration_s());
}

// For a rope that leaves the gripper part-way through the spiral: a stop every
// spiral_stop_every_s, and from each a way home that starts where the spiral is then, ends home
// and meets nothing — the straight line in joint space where that is free, else back along the
// spiral first to an earlier stop (or the start) and home from there. With a = 0 at R 25.5 mm
// the line from 3 s into the spiral passes the gripper base through the rod.
TEST(WrapMotion,
     FromEachStopInTheSpiralTheWayHomeBacksAlongTheSpiralWhereTheLineHomeMeetsSomething) {
  static const PlannedWrap flat(0.0255, 0.0);
  int backs = 0;
  for (const PlannedWrap* w : {&planned(), &flat}) {
    ASSERT_TRUE(w->motion.ok()) << w->motion.error().brief();
    const JointTrajectory& spiral = w->motion->spiral.trajectory;
    const std::vector<double>& stops = w->motion->spiral_stops_s;
    EXPECT_DOUBLE_EQ(w->motion->stop_braking_s, AuxOptions{}.stop_braking_s);
    const double every = AuxOptions{}.spiral_stop_every_s;
    ASSERT_EQ(stops.size(), static_cast<std::size_t>(std::ceil(spiral.duration_s() / every)) - 1);
    for (std::size_t k = 0; k < stops.size(); ++k) {
      const double t = stops[k];
      EXPECT_NEAR(t, every * static_cast<double>(k + 1), 1e-9);
      auto exit = plan_spiral_exit(*w->ik, *w->cc, w->motion.value(), t);
      ASSERT_TRUE(exit.ok()) << t << ": " << exit.error().brief();
      ASSERT_FALSE(exit->empty());
      const Eigen::VectorXd q = position_at(spiral, t);
      EXPECT_LT((exit->front().points.front().q - q).norm(), 1e-9) << t;
      for (std::size_t i = 0; i < exit->size(); ++i) {
        const JointTrajectory& part = exit.value()[i];
        if (i > 0) {
          EXPECT_LT((part.points.front().q - exit.value()[i - 1].points.back().q).norm(), 1e-9)
              << t;
        }
        EXPECT_TRUE(part.points.front().qd.isZero() && part.points.back().qd.isZero())
            << t << ": from rest to rest";
        for (const auto& p : part.points) EXPECT_FALSE(w->cc->first_contact(p.q).has_value()) << t;
      }
      EXPECT_LT((exit->back().points.back().q - w->home).norm(), 1e-9) << t;
      bool meets = false;
      for (int i = 0; i <= 200 && !meets; ++i)
        meets = w->cc->first_contact(q + (w->home - q) * (i / 200.0)).has_value();
      if (!meets) {
        EXPECT_EQ(exit->size(), 1u) << t << ": the line home is free";
        continue;
      }
      ++backs;
      // back along the spiral to an earlier stop, or to its start
      ASSERT_GE(exit->size(), 2u) << t;
      const Eigen::VectorXd& back_at = exit->front().points.back().q;
      bool on_spiral = (back_at - position_at(spiral, 0.0)).norm() < 1e-9;
      for (std::size_t j = 0; j < k; ++j)
        on_spiral = on_spiral || (back_at - position_at(spiral, stops[j])).norm() < 1e-9;
      EXPECT_TRUE(on_spiral) << t << ": the way back ends off the spiral's stops";
    }
  }
  EXPECT_GT(backs, 0) << "no stop whose line home meets something: the way back is untested";
}

// With no earlier stop to back up to (the stops cleared), the way home from where the line meets
// the rod runs back to the spiral's start and out the way the arm came in.
TEST(WrapMotion, WithNoEarlierStopWhoseLineHomeIsFreeTheWayHomeIsTheWayTheArmCame) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  WrapMotion m = w.motion.value();
  m.spiral_stops_s.clear();
  const double t = 3.0;  // the line home from here passes the gripper base through the rod
  auto exit = plan_spiral_exit(*w.ik, *w.cc, m, t);
  ASSERT_TRUE(exit.ok()) << exit.error().brief();
  ASSERT_EQ(exit->size(), 4u);  // back along the spiral, then connect, pick and approach reversed
  const JointTrajectory& spiral = m.segments[3].trajectory;
  EXPECT_LT((exit.value()[0].points.front().q - position_at(spiral, t)).norm(), 1e-9);
  EXPECT_LT((exit.value()[0].points.back().q - spiral.points.front().q).norm(), 1e-9);
  for (std::size_t i = 1; i < exit->size(); ++i) {
    const JointTrajectory& forward = m.segments[3 - i].trajectory;
    EXPECT_EQ(exit.value()[i].points.front().q, forward.points.back().q) << m.segments[3 - i].name;
    EXPECT_EQ(exit.value()[i].points.back().q, forward.points.front().q) << m.segments[3 - i].name;
  }
  EXPECT_LT((exit->back().points.back().q - w.home).norm(), 1e-9);
}

TEST(WrapMotion, ASpiralExitFromOutsideTheSpiralIsRejected) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  for (const double t : {0.0, -1.0, w.motion->spiral.trajectory.duration_s() + 1.0}) {
    auto exit = plan_spiral_exit(*w.ik, *w.cc, w.motion.value(), t);
    ASSERT_FALSE(exit.ok()) << t;
    EXPECT_EQ(exit.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(exit.error().message.find("inside the spiral"), std::string::npos)
        << exit.error().message;
  }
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

// Near the arm's reach (a 20.6 mm rod yawed −2.8° had the withdrawal's last waypoint 1 mm out of
// reach at R = 26 mm, and the search fell to R ≈ r): the withdrawal ends at the last waypoint
// the arm reaches once the gripper is withdraw_min_m from the rope, and fails only short of it.
// Here a 0.6 m line back from the rope, beyond any reach of YuMi's arm.
TEST(WrapMotion, AWithdrawalBeyondTheArmsReachEndsWhereTheReachEnds) {
  const PlannedWrap& w = planned();
  ASSERT_TRUE(w.motion.ok()) << w.motion.error().brief();
  const FeasibleSpiral& spiral = w.motion->spiral;
  AuxOptions far;
  far.withdraw_m = 0.6;
  auto m = plan_aux_motions(
      *w.ik, *w.cc, w.rod, 0.021, spiral, w.home, w.grasp_at(spiral.spiral), {}, far);
  ASSERT_TRUE(m.ok()) << m.error().brief();
  ASSERT_EQ(m->segments[5].name, "withdraw");
  const JointTrajectory& away = m->segments[5].trajectory;
  const Pose from = w.arm.fk(away.points.front().q), to = w.arm.fk(away.points.back().q);
  const Eigen::Vector3d moved = to.translation() - from.translation();
  EXPECT_GE(moved.norm(), far.withdraw_min_m - 1e-4);
  EXPECT_LT(moved.norm(), 0.5 * far.withdraw_m) << "the arm does not reach that far";
  // on the line: back along the gripper's base direction and up and forward, orientation kept
  const Pose slid = from * spiral_to_tip().inverse();  // the rope frame the line is built in
  const Eigen::Vector3d line = withdraw_pose(slid, far).translation() - slid.translation();
  EXPECT_LT((moved - moved.dot(line.normalized()) * line.normalized()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(from.linear().transpose() * to.linear()).angle(), 1e-3);
  for (const auto& s : m->segments) {
    for (const auto& p : s.trajectory.points)
      EXPECT_FALSE(w.cc->first_contact(p.q).has_value()) << s.name;
  }
  // the whole line required: no motion, the reason names the withdrawal's waypoint
  far.withdraw_min_m = far.withdraw_m;
  auto all = plan_aux_motions(
      *w.ik, *w.cc, w.rod, 0.021, spiral, w.home, w.grasp_at(spiral.spiral), {}, far);
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.error().code, ErrorCode::kUnreachable);
  EXPECT_NE(all.error().message.find("withdraw waypoint"), std::string::npos)
      << all.error().message;
}

}  // namespace
}  // namespace ropewrap::planning
