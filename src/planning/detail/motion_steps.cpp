#include "planning/detail/motion_steps.hpp"

#include <algorithm>
#include <sstream>

#include "core/units.hpp"

namespace ropewrap::planning::detail {

Result<std::vector<Eigen::VectorXd>> solve_poses(
    const IkSolver& ik,
    const std::string& name,
    const std::vector<Pose>& poses,
    const Eigen::VectorXd& seed,
    const std::function<std::optional<double>(std::size_t)>& wrist,
    int wrist_index,
    double max_step_rad,
    const Pose& to_tip,
    std::size_t required) {
  std::vector<Eigen::VectorXd> knots{seed};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::optional<FixedJoint> fixed;
    if (const auto w = wrist(i)) fixed = FixedJoint{wrist_index, *w};
    auto s = ik.solve(poses[i] * to_tip, knots.back(), fixed);
    if (!s) {
      if (i >= required) break;
      return make_error(ErrorCode::kUnreachable,
                        name + " waypoint " + std::to_string(i + 1) + " of " +
                            std::to_string(poses.size()) + ": " + s.error().message);
    }
    Eigen::Index joint;
    const double step = (s->q - knots.back()).cwiseAbs().maxCoeff(&joint);
    if (knots.size() > 1 && step > max_step_rad) {
      if (i >= required) break;
      std::ostringstream m;
      m.precision(3);
      m << name << " waypoint " << i + 1 << ": branch jump, joint " << ik.arm().joint_names()[joint]
        << " moves " << rad_to_deg(step) << " deg in one step";
      return make_error(ErrorCode::kUnreachable, m.str());
    }
    knots.push_back(s->q);
  }
  return knots;
}

Result<JointTrajectory> timed_free(const IkSolver& ik,
                                   const CollisionChecker& collisions,
                                   const std::string& name,
                                   const std::vector<Eigen::VectorXd>& knots,
                                   const FeasibilityOptions& o,
                                   const std::vector<std::size_t>& stops) {
  std::vector<std::size_t> ends;
  for (std::size_t k : stops) {
    if (k == 0 || k + 1 >= knots.size() || (!ends.empty() && k <= ends.back())) {
      return make_error(ErrorCode::kInvalidArgument,
                        name + ": stop at knot " + std::to_string(k) +
                            ", expected increasing inner knots of " + std::to_string(knots.size()));
    }
    ends.push_back(k);
  }
  ends.push_back(knots.empty() ? 0 : knots.size() - 1);
  JointTrajectory joined;
  std::size_t begin = 0;
  for (std::size_t end : ends) {
    // (no knots: an empty piece, which time_parameterise refuses)
    const std::vector<Eigen::VectorXd> piece(
        knots.begin() + static_cast<std::ptrdiff_t>(begin),
        knots.begin() + static_cast<std::ptrdiff_t>(std::min(end + 1, knots.size())));
    auto t = time_parameterise(ik.arm().joint_names(), piece, ik.arm().max_velocity(), o.timing);
    if (!t) return make_error(t.error().code, name + ": " + t.error().message);
    if (joined.points.empty()) {
      joined = std::move(t).value();
    } else {  // the piece starts at rest where the last one ended
      const double t0 = joined.duration_s();
      for (std::size_t i = 1; i < t->points.size(); ++i) {
        joined.points.push_back(t->points[i]);
        joined.points.back().time_s += t0;
      }
    }
    begin = end;
  }
  if (auto c = first_contact_along(collisions, joined, o.collision_step_rad)) {
    return make_error(ErrorCode::kUnreachable, name + ": " + *c);
  }
  return joined;
}

FeasibilityOptions free_space(const FeasibilityOptions& o) {
  FeasibilityOptions out = o;
  out.timing = o.free_space_timing;
  return out;
}

}  // namespace ropewrap::planning::detail
