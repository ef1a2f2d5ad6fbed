#pragma once
// The auxiliary motions of the paper's §IV-C as gripper poses (the spiral's rope-frame
// convention of spiral_path.hpp, in the world), before any IK:
// - pick: the entry pose (the grasp pose backed off along the gripper's approach and to the
//   side, the author's (−0.01, 0, −0.06) m tool offset), the grasp pose at the perceived grasp
//   point with the spiral's θ = 0 orientation, and the connection pose (the spiral's first
//   waypoint);
// - release: a straight line from the spiral's end down the rope, keeping the orientation,
//   then the open gripper withdrawn along its base direction and up and forward (as far as the
//   arm reaches, at least withdraw_min_m);
// - alignment: the gripper (optionally turned about the vertical; the paper turns it 90°) in
//   front of the hanging section, pushing it back toward the robot until it hangs under the
//   rod, then away.

#include <vector>

#include "core/pose.hpp"
#include "planning/spiral_path.hpp"

namespace ropewrap::planning {

struct AuxOptions {
  double entry_back_m{0.06};     //!< entry: back along the gripper's base direction [m]
  double entry_side_m{0.01};     //!< and to the side, along the rope frame's z [m]
  double slide_m{0.15};          //!< release slide down the rope [m]
  double withdraw_m{0.08};       //!< open gripper: back along its base direction [m]
  double withdraw_lift_m{0.05};  //!< and up and forward [m]
  //! The withdrawal ends where the arm's reach does, but only once the gripper has come this far
  //! along it from the rope [m]
  double withdraw_min_m{0.05};
  double align_front_m{0.05};  //!< alignment: this far in front of the rope's line [m]
  double align_below_m{0.12};  //!< and this far below the rod's lower edge [m]
  double align_turn_rad{0};    //!< turn about the vertical before pushing (paper: 90°; 0 here:
                               //!< the turned pose has no IK solution near the rod on YuMi)
  double step_m{0.01};         //!< straight-line segments are sampled this densely [m]
  double spiral_stop_every_s{1.0};  //!< spacing of the spiral's stops (0: none) [s]
  double stop_braking_s{0.3};       //!< the arm's braking along the spiral to a stop [s]
};

struct PickPoses {
  Pose entry, grasp, connection;
};

//! `p_world_grasp` is perception's active-section grasp point (grasp_length_below_rod_m).
PickPoses pick_poses(const Pose& T_world_rod,
                     const SpiralParams& spiral,
                     int samples,
                     const Eigen::Vector3d& p_world_grasp,
                     const AuxOptions& options = {});

//! The release slide from the spiral's end pose, sampled every step_m, end included.
std::vector<Pose> release_line(const Pose& spiral_end, const AuxOptions& options = {});

//! Where the open gripper goes after the slide.
Pose withdraw_pose(const Pose& after_slide, const AuxOptions& options = {});

//! The alignment push: the gripper (now at `T_world_gripper`) turned by align_turn_rad about
//! the vertical, in front of the hanging section, the push end under the rod's front, and
//! away; `rope_axial_m` is the section's rod-frame y.
std::vector<Pose> alignment_poses(const Pose& T_world_rod,
                                  const Pose& T_world_gripper,
                                  double rod_radius_m,
                                  double rope_axial_m,
                                  const AuxOptions& options = {});

//! Poses from `a` to `b` on a straight line (orientation slerped), every step_m, both ends
//! included.
std::vector<Pose> straight_line(const Pose& a, const Pose& b, double step_m);

}  // namespace ropewrap::planning
