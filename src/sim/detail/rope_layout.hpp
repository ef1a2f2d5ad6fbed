#pragma once
// Initial rope shape (private to src/sim): the centreline of a rope that rides over the rod,
// optionally with full pre-wrap turns, resampled into equal segments, and the hinge2 angles
// that make a chain of straight capsules reproduce it exactly.
//
// The centreline runs: fixed end (13 mm below the rod's lower edge on the back side, −x, and
// optionally along the rod toward −y) →
// tangent point A → helix over the top (the drape, half a turn) and `prewraps` full turns at
// pitch d + 0.5 mm → departure point B on the front → straight to the gripper's θ = 0 point →
// tail straight down to the table, then along the table toward the camera.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/pose.hpp"

namespace ropewrap::sim::detail {

struct RopeLayoutInput {
  Pose T_world_rod;  //!< rod frame (spiral_path.hpp)
  double rod_radius_m{0.021};
  double rope_radius_m{0.0035};
  double rope_length_m{0.9};
  double segment_length_m{0.0075};
  int prewraps{0};
  double fixed_below_rod_m{0.013};  //!< l_gp of the fixed section below the rod's lower edge
  double fixed_along_rod_m{0.0};  //!< the fixed end this far toward −y from A (a slanted section)
  double axial_start_m{-0.02};    //!< rod-frame y where the rope leaves the fixed section
  Eigen::Vector3d p_rod_grasp{0.021, 0, -0.19};  //!< gripper rope point at θ = 0, rod frame
  double table_z_m{0.0};                         //!< world z of the tabletop
};

struct RopeLayout {
  std::vector<Eigen::Vector3d> nodes;      //!< N+1 segment end points, world [m]
  std::vector<Eigen::Quaterniond> frames;  //!< N segment frames (x along the segment), world
  std::vector<Eigen::Vector2d> hinge;      //!< N hinge2 angles (about local y, then z) of
                                           //!< segment i relative to i−1; hinge[0] unused
  double axial_departure_m{0};             //!< rod-frame y of the departure point B
  int grasp_segment{0};                    //!< segment passing through p_rod_grasp
};

//! Builds the layout; segment count = round(length / segment_length).
RopeLayout layout_rope(const RopeLayoutInput& in);

}  // namespace ropewrap::sim::detail
