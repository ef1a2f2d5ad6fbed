#pragma once
// The paper's canonical wrapping motion (§IV-B, eq. `spiral`): the rope point of the gripper
// follows an involute-like spiral around the rod while the gripper turns by the wrap angle θ
// about the rod axis.
//
// Rod frame (RodSpec::T_world_rod): origin at the rod centre, y = rod axis, x toward the
// front (camera side, where the active section hangs), z up. The paper's 2-D cross-section
// frame is x2d = x, y2d = −z (down), z2d = y. At θ = 0 the gripper hangs L = 2πR + L′ straight
// below the front tangent point B; at θ = 2π it is L′ below it again, advanced by a along y.

#include <vector>

#include "core/pose.hpp"

namespace ropewrap::planning {

struct SpiralParams {
  double radius_m{0.021};    //!< R = r_rod + ε, the spiral's base radius [m]
  double lprime_m{0.06};     //!< L′, safe distance for the gripper's size [m]
  double advance_m{0.02};    //!< a, axial displacement of the gripper over one wrap [m]
  double axial_origin_m{0};  //!< rod-frame y of the departure point B at θ = 0 [m]

  //! L = 2πR + L′, the rope length from B to the grasp point [m].
  double rope_length_to_grasp_m() const;
};

//! Pose of the gripper's rope frame in the rod frame at wrap angle θ [rad]:
//! position from eq. `spiral`; x axis along the rope from the tangent point B′ toward the
//! gripper, (−sin θ, cos θ) in the cross-section; y axis = rod axis; z = x × y (radially
//! outward at θ = 0). The frame is turned by exactly θ about the rod axis.
Pose spiral_pose_in_rod(const SpiralParams& params, double theta_rad);

}  // namespace ropewrap::planning
