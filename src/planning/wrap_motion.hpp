#pragma once
// One wrap's whole left-arm motion (paper §IV-B/C): approach, pick, connection, the spiral,
// the release slide, withdrawal, the alignment push and the return home (so the camera sees
// the hanging section for the next grasp point), each a timed joint trajectory that is
// IK-solved waypoint by waypoint (seeded from the previous one), within the limits and
// collision-free, with the gripper command that follows it.
//
// The spiral comes from the feasibility search (its R and L′ fix L = 2πR + L′); perception then
// gives the grasp point at l_gp = L − r_rod (grasp_length_below_rod_m), and `plan_aux_motions`
// builds the rest around it. Entry, grasp and connection are solved backwards from the spiral's
// first configuration with axis 6 held at its value there (from the home seed the paper's 216° has
// no solution at the entry pose; 7-joint solutions drift along the redundancy by up to 165° of axis
// 6); the release keeps the spiral's last axis-6 value, and so do withdrawal and alignment. The
// withdrawal ends where the arm's reach does once the gripper is AuxOptions::withdraw_min_m from
// the rope (its far end only moves the gripper farther away; at a rod near the reach's edge it had
// rejected every R but R ≈ r).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "planning/aux_motions.hpp"
#include "planning/feasibility_search.hpp"

namespace ropewrap::planning {

enum class GripperCommand { kNone, kClose, kOpen };

struct MotionSegment {
  std::string name;  //!< approach, pick, connect, spiral, release, withdraw, align, home
  JointTrajectory trajectory;
  GripperCommand after{GripperCommand::kNone};
};

struct WrapMotion {
  FeasibleSpiral spiral;
  std::vector<MotionSegment> segments;
  //! Where the arm may come to rest in the spiral when the rope leaves the gripper part-way (its
  //! end pulled through), instead of finishing a spiral, slide and withdrawal that hold nothing:
  //! every AuxOptions::spiral_stop_every_s along the spiral's trajectory [s], increasing. The way
  //! home from a stop is planned once the arm is there (plan_spiral_exit).
  std::vector<double> spiral_stops_s;
  double stop_braking_s{0};  //!< how long the arm takes to brake to a stop (AuxOptions)
  //! Straight home from the end of "withdraw", for a wrap whose rope is no longer in the gripper
  //! after the spiral: the alignment would push a section that is about to be unwrapped. Empty
  //! when that move is not collision-free (the segments' own way home serves then).
  std::optional<JointTrajectory> home_after_withdraw;
  double duration_s() const;  //!< of the segments
};

//! Errors: kUnreachable naming the segment, the waypoint and the IK or collision failure;
//! kInvalidArgument (a non-finite grasp point or a start of the wrong size).
Result<WrapMotion> plan_aux_motions(const IkSolver& ik,
                                    const CollisionChecker& collisions,
                                    const Pose& T_world_rod,
                                    double rod_radius_m,
                                    const FeasibleSpiral& spiral,
                                    const Eigen::VectorXd& q_start,
                                    const Eigen::Vector3d& p_world_grasp,
                                    const FeasibilityOptions& options = {},
                                    const AuxOptions& aux = {});

//! The feasibility search with the auxiliary motions as part of the test: the first (R, L′) whose
//! spiral and pick/connection/release/withdraw/align motions all plan, with the chosen spiral's
//! stops. `grasp_point(spiral)` gives the active section's grasp point for that spiral's L
//! (perception's, or geometric_grasp_point). Errors as find_feasible_spiral's, the aux failures
//! in the list.
Result<WrapMotion> plan_wrap_motion(
    const IkSolver& ik,
    const CollisionChecker& collisions,
    const Pose& T_world_rod,
    double rod_radius_m,
    const SpiralParams& start,
    const Eigen::VectorXd& q_start,
    const std::function<Eigen::Vector3d(const SpiralParams&)>& grasp_point,
    const FeasibilityOptions& options = {},
    const AuxOptions& aux = {});

//! The way home from the spiral stopped at `stop_s` (the arm at rest there, the rope gone), as
//! trajectories to run in order, each timed from rest to rest and collision-checked: the
//! straight joint-space line home where it meets nothing; else back along the spiral to the
//! latest of the earlier stops whose line home is free, then that line; else back to the
//! spiral's start and the connection, pick and approach run backwards (the way the arm came,
//! free by construction). Home is where the approach starts. Errors: kInvalidArgument (a stop
//! outside the spiral, a motion without its approach, pick, connect and spiral), kUnreachable
//! (the way back along the spiral did not time or check, which its forward run rules out).
Result<std::vector<JointTrajectory>> plan_spiral_exit(const IkSolver& ik,
                                                      const CollisionChecker& collisions,
                                                      const WrapMotion& motion,
                                                      double stop_s,
                                                      const FeasibilityOptions& options = {});

//! The active section's grasp length l_gp below the rod's lower edge for a spiral: L − r_rod.
//! The spiral starts with rope length L from the front tangent point B, which lies at the rod
//! axis' height, r above the lower edge; the paper's l_gp = L would leave r of slack at θ = 0
//! (measured: the wrap's gap 7.9 mm instead of 1.7 mm; docs/design-notes.md).
double grasp_length_below_rod_m(const SpiralParams& spiral, double rod_radius_m);

//! The rope's grasp point when perception has not given one: on the hanging section, tangent
//! to the rod's front (rope diameter d), grasp_length_below_rod_m below the rod's lower edge,
//! at the spiral's axial origin.
Eigen::Vector3d geometric_grasp_point(const Pose& T_world_rod,
                                      double rod_radius_m,
                                      double rope_diameter_m,
                                      const SpiralParams& spiral);

}  // namespace ropewrap::planning
