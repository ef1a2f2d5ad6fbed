#pragma once
// The paper's L′/R feasibility search (§V: L′ ∈ [20, 60] mm, then R − 5 mm), stricter than
// the paper: a spiral counts only if every waypoint solves on one branch (wrap_path.hpp), the
// timed joint trajectory stays within the velocity and acceleration limits (trajectory.hpp),
// and every trajectory point is collision-free (collision_checker.hpp). For each R from the
// requested one down by `radius_step_m` (never below the rod's radius), L′ runs from
// `lprime_max_m` down to `lprime_min_m` by `lprime_step_m`; the first feasible pair wins.
// When none is, and `radius_ceiling_m` lies above the requested R, R then climbs from the
// requested one by `radius_up_step_m` up to the ceiling (not in the paper: its R only ever
// fell, but the radial feedback can ask for an R below the smallest one the arm can lay, and
// the nearest feasible R above it serves better than none). Every rejected pair is reported
// with its reason.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "planning/collision_checker.hpp"
#include "planning/trajectory.hpp"
#include "planning/wrap_path.hpp"

namespace ropewrap::planning {

struct FeasibleSpiral;

struct FeasibilityOptions {
  double lprime_max_m{0.06};
  double lprime_min_m{0.02};
  double lprime_step_m{0.01};
  double radius_step_m{0.005};
  double radius_ceiling_m{0};  //!< climb up to this R when nothing below is feasible (0: never)
  double radius_up_step_m{0.002};
  WrapPathOptions path;
  //! The spiral, the motions that handle the rope, and the way home after the alignment push
  TimingOptions timing;
  //! The moves in free space, the gripper empty and away from the rope (the approach to the
  //! pick's entry, the ways home after a lost rope, the right arm's approach to its hold): at the
  //! URDF's velocity limits, as the paper's YuMi ran ("100 % speed")
  TimingOptions free_space_timing{1.0};
  double collision_step_rad{0.03};  //!< trajectories are collision-checked at least this densely
  //! Further test of a candidate that passed (e.g. the pick and release motions around it):
  //! the reason it is rejected, or nothing to accept it.
  std::function<std::optional<std::string>(const FeasibleSpiral&)> accept;
};

struct FeasibleSpiral {
  SpiralParams spiral;  //!< the chosen R and L′ (a and the axial origin as asked)
  JointPath path;
  JointTrajectory trajectory;
  //! "R 31.5 mm, L' 60 mm: yumi_link_4_l touches rod at t = ..."
  std::vector<std::string> rejected;
};

//! Errors: kInvalidArgument (a rod radius <= 0, an empty L′ range), kUnreachable when no pair
//! is feasible: the message lists every pair tried and why it failed.
Result<FeasibleSpiral> find_feasible_spiral(const IkSolver& ik,
                                            const CollisionChecker& collisions,
                                            const Pose& T_world_rod,
                                            double rod_radius_m,
                                            const SpiralParams& start,
                                            const Eigen::VectorXd& seed,
                                            const FeasibilityOptions& options = {});

}  // namespace ropewrap::planning
