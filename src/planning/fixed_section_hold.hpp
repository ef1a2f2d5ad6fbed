#pragma once
// The right arm's grasp of the fixed section (paper §IV-C: "the fixed section ... held by the
// robot's right gripper", l_gp = 13 mm below the rod): an approach from home to an entry pose,
// a straight-line pick onto the section, then the gripper closes and the arm holds still for
// the whole session.
//
// The section hangs behind the rod, tangent to it (slanting along it to a grasp placed
// HoldOptions::along_rod_m away from the wrap zone). The gripper grasps it at its finger tips
// (tip frame, e.g. `gripper_r_tip`), fingers horizontal and pointing away from the robot, the
// rope vertical between them: the rope point at the tips keeps the fingers out from under the
// rod, and the gripper's body stays behind it. The approach direction is searched over yaw
// angles about the vertical, the rope direction over up and down; the first collision-free,
// limit-respecting solution wins.

#include <vector>

#include "core/pose.hpp"
#include "core/result.hpp"
#include "planning/collision_checker.hpp"
#include "planning/feasibility_search.hpp"
#include "planning/ik_solver.hpp"
#include "planning/trajectory.hpp"

namespace ropewrap::planning {

struct HoldOptions {
  //! l_gp of the fixed section below the rod's lower edge. The paper's 13 mm puts YuMi's coarse
  //! gripper box (84 x 70 mm) in the left gripper's path at θ ≈ 35° for every (R, L′) on the
  //! paper scenarios' rod; from 40 mm on, every start of the wrap zone plans.
  double below_rod_m{0.04};
  //! The grasp this far along the rod from where the section leaves it, away from the wrap zone
  //! (rod-frame −y), the section slanting down to it: the left arm's spiral at a negative
  //! advance passes over the section's axial place (the session holds 30 mm along:
  //! control::ControllerConfig::hold_along_rod_m)
  double along_rod_m{0.0};
  double entry_back_m{0.06};  //!< entry: this far back along the approach direction [m]
  double step_m{0.01};        //!< the pick line is sampled this densely [m]
  //! approach directions tried, about +z from +x: positive yaws keep the gripper body on the
  //! right arm's side (−y), away from the left arm's wrapping zone
  std::vector<double> yaw_deg{60, 45, 30, 15, 0};
};

struct FixedSectionHold {
  Pose T_world_tip{Pose::Identity()};  //!< the grasp
  double yaw_rad{0};                   //!< the approach direction chosen
  JointTrajectory approach;            //!< home → entry
  JointTrajectory pick;                //!< entry → grasp (close after it)
  std::vector<std::string> rejected;   //!< every direction tried before, with its reason
};

//! Rod-frame y of the fixed section (where the rope meets the rod's back, A) from the
//! departure point B where the active section leaves its front: the operator's drape lays
//! prewraps + ½ turns from A to B, touching, one rope diameter along the axis per turn.
double fixed_section_axial_m(double departure_axial_m, double rope_diameter_m, int prewraps);

//! `ik` is the right arm's (tip at the finger tips); `collisions` moves that arm. `axial_m` is
//! the rod-frame y where the section leaves the rod; the grasp is options.along_rod_m before
//! it. Errors: kInvalidArgument (a non-finite rod pose, radius or diameter <= 0, a start of the
//! wrong size), kUnreachable listing each direction's failure.
Result<FixedSectionHold> plan_fixed_section_hold(const IkSolver& ik,
                                                 const CollisionChecker& collisions,
                                                 const Pose& T_world_rod,
                                                 double rod_radius_m,
                                                 double rope_diameter_m,
                                                 double axial_m,
                                                 const Eigen::VectorXd& q_start,
                                                 const HoldOptions& options = {},
                                                 const FeasibilityOptions& timing = {});

}  // namespace ropewrap::planning
