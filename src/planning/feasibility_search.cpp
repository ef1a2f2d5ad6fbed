#include "planning/feasibility_search.hpp"

#include <sstream>
#include <vector>

#include "core/units.hpp"

namespace ropewrap::planning {

Result<FeasibleSpiral> find_feasible_spiral(const IkSolver& ik,
                                            const CollisionChecker& collisions,
                                            const Pose& T_world_rod,
                                            double rod_radius_m,
                                            const SpiralParams& start,
                                            const Eigen::VectorXd& seed,
                                            const FeasibilityOptions& o) {
  if (!(rod_radius_m > 0) || !(o.lprime_min_m > 0) || o.lprime_max_m < o.lprime_min_m ||
      !(o.lprime_step_m > 0) || !(o.radius_step_m > 0) || !(o.radius_up_step_m > 0)) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "feasibility search: expected a rod radius > 0 and 0 < L'min <= L'max with positive steps");
  }
  FeasibleSpiral out;
  const auto label = [](double R, double lp) {
    std::ostringstream s;
    s.precision(3);
    s << "R " << m_to_mm(R) << " mm, L' " << m_to_mm(lp) << " mm: ";
    return s.str();
  };
  std::vector<double> radii;
  for (double R = start.radius_m; R >= rod_radius_m - 1e-9; R -= o.radius_step_m)
    radii.push_back(R);
  const std::size_t downward = radii.size();
  for (double R = start.radius_m + o.radius_up_step_m; R <= o.radius_ceiling_m + 1e-9;
       R += o.radius_up_step_m) {
    radii.push_back(R);
  }
  for (const double R : radii) {
    for (double lp = o.lprime_max_m; lp >= o.lprime_min_m - 1e-9; lp -= o.lprime_step_m) {
      SpiralParams s = start;
      s.radius_m = R;
      s.lprime_m = lp;
      WrapPathOptions path_options = o.path;
      path_options.check_waypoint = [&](const Eigen::VectorXd& q) {
        return collisions.first_contact(q);
      };
      path_options.check_target = [&](const Pose& T_world_tip) {
        return collisions.first_contact_at_tip(T_world_tip);
      };
      auto path = plan_spiral(ik, T_world_rod, s, seed, path_options);
      if (!path) {
        out.rejected.push_back(label(R, lp) + path.error().message);
        continue;
      }
      auto traj =
          time_parameterise(ik.arm().joint_names(), path->q, ik.arm().max_velocity(), o.timing);
      if (!traj) {
        out.rejected.push_back(label(R, lp) + traj.error().message);
        continue;
      }
      // the knots were checked as they were solved; now the points between them
      if (auto contact = first_contact_along(collisions, traj.value(), o.collision_step_rad)) {
        out.rejected.push_back(label(R, lp) + *contact);
        continue;
      }
      out.spiral = s;
      out.path = std::move(path).value();
      out.trajectory = std::move(traj).value();
      if (o.accept) {
        if (auto reason = o.accept(out)) {
          out.rejected.push_back(label(R, lp) + *reason);
          continue;
        }
      }
      return out;
    }
  }
  std::string all;
  for (const auto& r : out.rejected) all += "\n  " + r;
  std::ostringstream range;
  range.precision(3);
  range << "R from " << m_to_mm(start.radius_m) << " mm down to r";
  if (radii.size() > downward) {
    range << ", then up to " << m_to_mm(o.radius_ceiling_m) << " mm";
  }
  return make_error(ErrorCode::kUnreachable,
                    "no feasible spiral for this rod (" + range.str() + "):" + all);
}

}  // namespace ropewrap::planning
