#include "planning/fixed_section_hold.hpp"

#include <cmath>
#include <sstream>

#include "core/units.hpp"
#include "planning/aux_motions.hpp"
#include "planning/detail/motion_steps.hpp"

namespace ropewrap::planning {

double fixed_section_axial_m(double departure_axial_m, double rope_diameter_m, int prewraps) {
  return departure_axial_m - (prewraps + 0.5) * rope_diameter_m;
}

Result<FixedSectionHold> plan_fixed_section_hold(const IkSolver& ik,
                                                 const CollisionChecker& collisions,
                                                 const Pose& T_world_rod,
                                                 double r,
                                                 double d,
                                                 double axial_m,
                                                 const Eigen::VectorXd& q_start,
                                                 const HoldOptions& o,
                                                 const FeasibilityOptions& fo) {
  if (!T_world_rod.matrix().allFinite() || !(r > 0) || !(d > 0) || !std::isfinite(axial_m)) {
    return make_error(ErrorCode::kInvalidArgument,
                      "fixed-section hold: expected a finite rod pose and axial position, radius "
                      "and diameter > 0");
  }
  if (q_start.size() != ik.arm().dof()) {
    return make_error(ErrorCode::kInvalidArgument,
                      "fixed-section hold: the start has " + std::to_string(q_start.size()) +
                          " joints, expected " + std::to_string(ik.arm().dof()));
  }
  // the section: behind the rod (rod-frame −x), tangent, l_gp below the lower edge
  const Eigen::Vector3d p =
      T_world_rod * Eigen::Vector3d(-(r + 0.5 * d), axial_m - o.along_rod_m, -(r + o.below_rod_m));
  const auto free_wrist = [](std::size_t) { return std::optional<double>(); };
  FixedSectionHold out;
  for (double yaw_deg : o.yaw_deg) {
    for (double up : {1.0, -1.0}) {
      const double yaw = deg_to_rad(yaw_deg);
      // tip frame: z along the approach (toward the finger tips), y along the rope, x = y × z
      const Eigen::Vector3d z(std::cos(yaw), std::sin(yaw), 0);
      const Eigen::Vector3d y(0, 0, up);
      Pose T = Pose::Identity();
      T.linear().col(0) = y.cross(z);
      T.linear().col(1) = y;
      T.linear().col(2) = z;
      T.translation() = p;
      Pose entry = T;
      entry.translation() -= o.entry_back_m * z;
      std::ostringstream label;
      label << "yaw " << yaw_deg << " deg, rope " << (up > 0 ? "up" : "down") << ": ";
      auto line = detail::solve_poses(ik,
                                      "hold pick",
                                      straight_line(entry, T, o.step_m),
                                      q_start,
                                      free_wrist,
                                      0,
                                      fo.path.max_joint_step_rad,
                                      Pose::Identity());
      if (!line) {
        out.rejected.push_back(label.str() + line.error().message);
        continue;
      }
      // the pick line's first configuration is reached from home in joint space
      std::vector<Eigen::VectorXd> pick_knots(line->begin() + 1, line->end());
      auto approach = detail::timed_free(
          ik, collisions, "hold approach", {q_start, pick_knots.front()}, detail::free_space(fo));
      if (!approach) {
        out.rejected.push_back(label.str() + approach.error().message);
        continue;
      }
      auto pick = detail::timed_free(ik, collisions, "hold pick", pick_knots, fo);
      if (!pick) {
        out.rejected.push_back(label.str() + pick.error().message);
        continue;
      }
      out.T_world_tip = T;
      out.yaw_rad = yaw;
      out.approach = std::move(approach).value();
      out.pick = std::move(pick).value();
      return out;
    }
  }
  std::ostringstream m;
  m << "no collision-free right-arm grasp of the fixed section " << m_to_mm(o.below_rod_m)
    << " mm below the rod:";
  for (const auto& why : out.rejected) m << "\n  " << why;
  return make_error(ErrorCode::kUnreachable, m.str());
}

}  // namespace ropewrap::planning
