#include "planning/wrap_motion.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <sstream>

#include "core/units.hpp"
#include "planning/detail/motion_steps.hpp"

namespace ropewrap::planning {

using detail::free_space;
using detail::solve_poses;
using detail::timed_free;

double WrapMotion::duration_s() const {
  double d = 0;
  for (const auto& s : segments) d += s.trajectory.duration_s();
  return d;
}

double grasp_length_below_rod_m(const SpiralParams& spiral, double rod_radius_m) {
  return spiral.rope_length_to_grasp_m() - rod_radius_m;
}

Eigen::Vector3d geometric_grasp_point(const Pose& T_world_rod,
                                      double r,
                                      double d,
                                      const SpiralParams& spiral) {
  return T_world_rod * Eigen::Vector3d(r + 0.5 * d,
                                       spiral.axial_origin_m,
                                       -r - grasp_length_below_rod_m(spiral, r));
}

Result<WrapMotion> plan_aux_motions(const IkSolver& ik,
                                    const CollisionChecker& collisions,
                                    const Pose& T_world_rod,
                                    double rod_radius_m,
                                    const FeasibleSpiral& spiral,
                                    const Eigen::VectorXd& q_start,
                                    const Eigen::Vector3d& p_world_grasp,
                                    const FeasibilityOptions& o,
                                    const AuxOptions& aux) {
  if (!p_world_grasp.allFinite())
    return make_error(ErrorCode::kInvalidArgument, "the grasp point is not finite");
  if (q_start.size() != ik.arm().dof()) {
    return make_error(ErrorCode::kInvalidArgument,
                      "the start configuration has " + std::to_string(q_start.size()) +
                          " joints, expected " + std::to_string(ik.arm().dof()));
  }
  const WrapPathOptions& wp = o.path;
  const int wi = wp.wrist_index;
  const double w_last =
      wp.wrist_start_rad + (wp.wrist_end_rad - wp.wrist_start_rad) * (wp.samples - 1) / wp.samples;
  const auto fixed_at = [](double w) {
    return [w](std::size_t) { return std::optional<double>(w); };
  };
  WrapMotion out;
  out.spiral = spiral;
  // a segment timed by `timing` (o, or free_space(o) for the empty gripper away from the rope)
  const auto add_timed = [&](const FeasibilityOptions& timing,
                             const std::string& name,
                             const std::vector<Eigen::VectorXd>& knots,
                             GripperCommand after,
                             const std::vector<std::size_t>& stops) -> Status {
    auto t = timed_free(ik, collisions, name, knots, timing, stops);
    if (!t) return t.error();
    out.segments.push_back({name, std::move(t).value(), after});
    return Status{};
  };
  const auto add = [&](const std::string& name,
                       const std::vector<Eigen::VectorXd>& knots,
                       GripperCommand after,
                       const std::vector<std::size_t>& stops = {}) {
    return add_timed(o, name, knots, after, stops);
  };
  const PickPoses pick = pick_poses(T_world_rod, spiral.spiral, wp.samples, p_world_grasp, aux);
  // Pick and connection are solved backwards from the spiral's first configuration so that
  // the three share one branch, axis 6 following the gripper's turn about the rod axis as in
  // the spiral (216° at the θ = 0 orientation of entry and grasp, turning to the spiral's first
  // value along the connection): connection (spiral start -> grasp), then pick (grasp -> entry).
  const double w_first = spiral.path.q.front()[wi];
  const auto backwards = [&](const std::string& name,
                             std::vector<Pose> poses,
                             const Eigen::VectorXd& from,
                             double w_from,
                             double w_to) -> Result<std::vector<Eigen::VectorXd>> {
    std::reverse(poses.begin(), poses.end());
    const double n = static_cast<double>(std::max<std::size_t>(1, poses.size() - 1));
    auto knots = solve_poses(
        ik,
        name,
        poses,
        from,
        [&](std::size_t i) { return std::optional<double>(w_to + (w_from - w_to) * i / n); },
        wi,
        wp.max_joint_step_rad);
    if (!knots) return knots.error();
    std::reverse(knots->begin(), knots->end());
    return knots;
  };
  auto connect = backwards("connect",
                           straight_line(pick.grasp, pick.connection, aux.step_m),
                           spiral.path.q.front(),
                           wp.wrist_start_rad,
                           w_first);
  if (!connect) return connect.error();
  connect->pop_back();  // the seed, re-added exactly:
  connect->back() =
      spiral.path.q.front();  // the connection pose's own solution is the spiral's start
  auto grasp = backwards("pick",
                         straight_line(pick.entry, pick.grasp, aux.step_m),
                         connect->front(),
                         wp.wrist_start_rad,
                         wp.wrist_start_rad);
  if (!grasp) return grasp.error();
  grasp->pop_back();
  // the empty gripper to the pick's entry, away from the rope: at the free-space speed
  if (Status s = add_timed(
          free_space(o), "approach", {q_start, grasp->front()}, GripperCommand::kNone, {});
      !s)
    return s.error();
  if (Status s = add("pick", grasp.value(), GripperCommand::kClose); !s) return s.error();
  if (Status s = add("connect", connect.value(), GripperCommand::kNone); !s) return s.error();
  out.segments.push_back({"spiral", spiral.trajectory, GripperCommand::kNone});
  // release: slide down the rope from the last waypoint, open
  const std::vector<Pose> slide_line =
      release_line(spiral.path.T_world_tip.back() * spiral_to_tip().inverse(), aux);
  auto slide = solve_poses(
      ik, "release", slide_line, spiral.path.q.back(), fixed_at(w_last), wi, wp.max_joint_step_rad);
  if (!slide) return slide.error();
  if (Status s = add("release", slide.value(), GripperCommand::kOpen); !s) return s.error();
  // withdraw, then the alignment push, axis 6 held (7-joint solutions drift along the arm's
  // redundancy from one waypoint to the next)
  const Pose& after_slide = slide_line.back();
  const Pose withdrawn = withdraw_pose(after_slide, aux);
  // (the line's end is only farther from the rope: near the arm's reach it may end before it)
  const std::vector<Pose> withdraw_line = straight_line(after_slide, withdrawn, aux.step_m);
  std::size_t required = 1;  // up to the first waypoint withdraw_min_m from the rope
  while (required < withdraw_line.size() &&
         (withdraw_line[required - 1].translation() - after_slide.translation()).norm() <
             aux.withdraw_min_m) {
    ++required;
  }
  auto away = solve_poses(ik,
                          "withdraw",
                          withdraw_line,
                          slide->back(),
                          fixed_at(w_last),
                          wi,
                          wp.max_joint_step_rad,
                          spiral_to_tip(),
                          required);
  if (!away) return away.error();
  if (Status s = add("withdraw", away.value(), GripperCommand::kNone); !s) return s.error();
  if (auto direct = timed_free(ik, collisions, "home", {away->back(), q_start}, free_space(o))) {
    out.home_after_withdraw = std::move(direct).value();
  }
  const auto align =
      alignment_poses(T_world_rod, withdrawn, rod_radius_m, spiral.spiral.axial_origin_m, aux);
  std::vector<Pose> align_path{align[0]};
  const auto in = straight_line(align[0], align[1], aux.step_m),
             back_out = straight_line(align[1], align[2], aux.step_m);
  align_path.insert(align_path.end(), in.begin() + 1, in.end());
  // the arm stops in front of the section (knot 1: the seed is knot 0) and at the end of the
  // push, where the path turns back (timed as one spline, the reversal made the push 8.8 s long)
  const std::vector<std::size_t> stops{1, align_path.size()};
  align_path.insert(align_path.end(), back_out.begin() + 1, back_out.end());
  auto push = solve_poses(
      ik, "align", align_path, away->back(), fixed_at(w_last), wi, wp.max_joint_step_rad);
  if (!push) return push.error();
  if (Status s = add("align", push.value(), GripperCommand::kNone, stops); !s) return s.error();
  // back to the start configuration, out of the camera's view of the hanging section, at the
  // rope's speed: the way home is also the pushed section's time to settle before the frame
  // (at the free-space speed, seeds 1–14 missed 7 picks instead of 3)
  if (Status s = add("home", {push->back(), q_start}, GripperCommand::kNone); !s) return s.error();
  return out;
}

Result<std::vector<JointTrajectory>> plan_spiral_exit(const IkSolver& ik,
                                                      const CollisionChecker& collisions,
                                                      const WrapMotion& motion,
                                                      double stop_s,
                                                      const FeasibilityOptions& o) {
  const auto& seg = motion.segments;
  if (seg.size() < 4 || seg[0].name != "approach" || seg[1].name != "pick" ||
      seg[2].name != "connect" || seg[3].name != "spiral" || seg[0].trajectory.points.empty()) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "a spiral exit needs the wrap's approach, pick, connect and spiral, in that order");
  }
  const JointTrajectory& spiral = seg[3].trajectory;
  if (!(stop_s > 0 && stop_s < spiral.duration_s())) {
    std::ostringstream m;
    m << "a spiral exit from t = " << stop_s << " s, expected inside the spiral's "
      << spiral.duration_s() << " s";
    return make_error(ErrorCode::kInvalidArgument, m.str());
  }
  const Eigen::VectorXd& q_home = seg[0].trajectory.points.front().q;
  // a line home from the stop itself, else from the earlier stops, latest first (backing along
  // the spiral to it), else, after the loop, back the way the arm came from the spiral's start
  std::vector<double> from{stop_s};
  for (auto t = motion.spiral_stops_s.rbegin(); t != motion.spiral_stops_s.rend(); ++t) {
    if (*t < stop_s - 1e-9) from.push_back(*t);
  }
  std::vector<JointTrajectory> out;
  const auto back_along_spiral_to = [&](double t_end) -> Status {
    // knots every 0.1 s of the spiral (its waypoints lie 5° of θ, about 0.1 s, apart), timed
    // afresh: the arm starts from rest at the stop
    constexpr double kKnotEvery_s = 0.1;
    std::vector<Eigen::VectorXd> knots{position_at(spiral, stop_s)};
    for (double t = stop_s - kKnotEvery_s; t > t_end + 0.5 * kKnotEvery_s; t -= kKnotEvery_s) {
      knots.push_back(position_at(spiral, t));
    }
    knots.push_back(position_at(spiral, t_end));
    auto back = timed_free(ik, collisions, "spiral back", knots, o);
    if (!back) return back.error();
    out.push_back(std::move(back).value());
    return {};
  };
  for (const double t : from) {
    auto home = timed_free(ik, collisions, "home", {position_at(spiral, t), q_home}, free_space(o));
    if (!home) continue;
    if (t < stop_s) {
      if (Status st = back_along_spiral_to(t); !st) return st.error();
    }
    out.push_back(std::move(home).value());
    return out;
  }
  // no line home from any stop: back the way the arm came
  if (Status st = back_along_spiral_to(0.0); !st) return st.error();
  for (int k = 2; k >= 0; --k) out.push_back(reversed(seg[static_cast<std::size_t>(k)].trajectory));
  return out;
}

Result<WrapMotion> plan_wrap_motion(
    const IkSolver& ik,
    const CollisionChecker& collisions,
    const Pose& T_world_rod,
    double rod_radius_m,
    const SpiralParams& start,
    const Eigen::VectorXd& q_start,
    const std::function<Eigen::Vector3d(const SpiralParams&)>& grasp_point,
    const FeasibilityOptions& options,
    const AuxOptions& aux) {
  std::optional<WrapMotion> motion;
  FeasibilityOptions o = options;
  o.accept = [&](const FeasibleSpiral& candidate) -> std::optional<std::string> {
    auto m = plan_aux_motions(ik,
                              collisions,
                              T_world_rod,
                              rod_radius_m,
                              candidate,
                              q_start,
                              grasp_point(candidate.spiral),
                              options,
                              aux);
    if (!m) return m.error().message;
    motion = std::move(m).value();
    return std::nullopt;
  };
  auto f = find_feasible_spiral(ik, collisions, T_world_rod, rod_radius_m, start, q_start, o);
  if (!f) return f.error();
  motion->spiral = std::move(f).value();
  if (aux.spiral_stop_every_s > 0) {
    for (double t = aux.spiral_stop_every_s; t < motion->spiral.trajectory.duration_s();
         t += aux.spiral_stop_every_s) {
      motion->spiral_stops_s.push_back(t);
    }
  }
  motion->stop_braking_s = aux.stop_braking_s;
  return std::move(*motion);
}

}  // namespace ropewrap::planning
