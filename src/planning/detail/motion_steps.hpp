#pragma once
// Steps shared by the planners of src/planning (private): IK of a pose sequence seeded
// waypoint to waypoint with branch-jump rejection, and timing + contact check of joint knots.

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "planning/collision_checker.hpp"
#include "planning/feasibility_search.hpp"
#include "planning/ik_solver.hpp"
#include "planning/trajectory.hpp"

namespace ropewrap::planning::detail {

//! IK of a pose sequence (spiral rope frames, or tip frames when `to_tip` is the identity),
//! seeded waypoint to waypoint; `wrist(i)` gives the prescribed axis 6 or nothing (all 7
//! joints solved). The seed is the first knot. Only the first `required` waypoints must solve
//! (all, by default): the first one after them that does not (no IK solution, or a branch jump)
//! ends the sequence at the waypoint before it — for a line whose far end is not needed, only
//! its start (a withdrawal). Errors: kUnreachable naming a failed waypoint among the first
//! `required`.
Result<std::vector<Eigen::VectorXd>> solve_poses(
    const IkSolver& ik,
    const std::string& name,
    const std::vector<Pose>& poses,
    const Eigen::VectorXd& seed,
    const std::function<std::optional<double>(std::size_t)>& wrist,
    int wrist_index,
    double max_step_rad,
    const Pose& to_tip = spiral_to_tip(),
    std::size_t required = std::numeric_limits<std::size_t>::max());

//! Times `knots` and checks the trajectory for contacts. The arm comes to rest at the knot
//! indices in `stops` (corners and reversals of the path: one spline through a reversal swings
//! past it, and its curvature there times the whole path slowly): each piece between them is
//! timed on its own and the pieces are joined. Errors: kUnreachable naming the contact,
//! kInvalidArgument for a stop that is not an inner knot.
Result<JointTrajectory> timed_free(const IkSolver& ik,
                                   const CollisionChecker& collisions,
                                   const std::string& name,
                                   const std::vector<Eigen::VectorXd>& knots,
                                   const FeasibilityOptions& o,
                                   const std::vector<std::size_t>& stops = {});

//! `o` with its free-space timing as the timing: for timed_free of a move in free space.
FeasibilityOptions free_space(const FeasibilityOptions& o);

}  // namespace ropewrap::planning::detail
