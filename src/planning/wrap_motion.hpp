#pragma once
// One wrap's whole left-arm motion (paper §IV-B/C): approach, pick, connection, the spiral,
// the release slide, withdrawal, the alignment push and the return home (so the camera sees
// the hanging section for the next grasp point), each a timed joint trajectory that is
// IK-solved waypoint by waypoint (seeded from the previous one), within the limits and
// collision-free, with the gripper command that follows it.
//
// The spiral comes from the feasibility search (its R and L′ fix L = 2πR + L′); perception then
// gives the grasp point at l_gp = L − r_rod (grasp_length_below_rod_m), and `plan_aux_motions` builds the rest around it. Entry,
// grasp and connection are solved backwards from the spiral's first configuration with axis 6
// held at its value there (from the home seed the paper's 216° has no solution at the entry
// pose; 7-joint solutions drift along the redundancy by up to 165° of axis 6); the release
// keeps the spiral's last axis-6 value, and so do withdrawal and alignment.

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
  std::string name;                          //!< approach, pick, connect, spiral, release, withdraw, align, home
  JointTrajectory trajectory;
  GripperCommand after{GripperCommand::kNone};
};

//! A place along the spiral where the arm can leave it for home: if the rope leaves the gripper
//! part-way (its end pulled through), the arm brakes along the spiral to rest at `time_s` and
//! runs `home`, instead of finishing a spiral, slide and withdrawal that hold nothing.
struct SpiralExit {
  double time_s{0};      //!< along the spiral's trajectory [s]
  JointTrajectory home;  //!< from the spiral's configuration at time_s, collision-checked
};

struct WrapMotion {
  FeasibleSpiral spiral;
  std::vector<MotionSegment> segments;
  //! Every AuxOptions::spiral_exit_every_s along the spiral where the straight way home is free
  //! of contacts (none where the arm would pass the rod), in time order.
  std::vector<SpiralExit> spiral_exits;
  double exit_braking_s{0};  //!< how long the arm takes to brake to an exit (AuxOptions)
  //! Straight home from the end of "withdraw", for a wrap whose rope is no longer in the gripper
  //! after the spiral: the alignment would push a section that is about to be unwrapped. Empty
  //! when that move is not collision-free (the segments' own way home serves then).
  std::optional<JointTrajectory> home_after_withdraw;
  double duration_s() const;  //!< of the segments
};

//! Errors: kUnreachable naming the segment, the waypoint and the IK or collision failure;
//! kInvalidArgument (a non-finite grasp point or a start of the wrong size).
Result<WrapMotion> plan_aux_motions(const IkSolver& ik, const CollisionChecker& collisions, const Pose& T_world_rod,
                                    double rod_radius_m, const FeasibleSpiral& spiral,
                                    const Eigen::VectorXd& q_start, const Eigen::Vector3d& p_world_grasp,
                                    const FeasibilityOptions& options = {}, const AuxOptions& aux = {});

//! The feasibility search with the auxiliary motions as part of the test: the first (R, L′) whose
//! spiral and pick/connection/release/withdraw/align motions all plan, with the chosen spiral's
//! exits. `grasp_point(spiral)` gives the active section's grasp point for that spiral's L
//! (perception's, or geometric_grasp_point). Errors as find_feasible_spiral's, the aux failures
//! in the list.
Result<WrapMotion> plan_wrap_motion(const IkSolver& ik, const CollisionChecker& collisions, const Pose& T_world_rod,
                                    double rod_radius_m, const SpiralParams& start, const Eigen::VectorXd& q_start,
                                    const std::function<Eigen::Vector3d(const SpiralParams&)>& grasp_point,
                                    const FeasibilityOptions& options = {}, const AuxOptions& aux = {});

//! The active section's grasp length l_gp below the rod's lower edge for a spiral: L − r_rod.
//! The spiral starts with rope length L from the front tangent point B, which lies at the rod
//! axis' height, r above the lower edge; the paper's l_gp = L would leave r of slack at θ = 0
//! (measured: the wrap's gap 7.9 mm instead of 1.7 mm; docs/design-notes.md).
double grasp_length_below_rod_m(const SpiralParams& spiral, double rod_radius_m);

//! The rope's grasp point when perception has not given one: on the hanging section, tangent
//! to the rod's front (rope diameter d), grasp_length_below_rod_m below the rod's lower edge,
//! at the spiral's axial origin.
Eigen::Vector3d geometric_grasp_point(const Pose& T_world_rod, double rod_radius_m, double rope_diameter_m,
                                      const SpiralParams& spiral);

}  // namespace ropewrap::planning
