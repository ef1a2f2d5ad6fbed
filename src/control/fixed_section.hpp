#pragma once
// Where the rope's sections leave the rod, read off a frame, and where the fixed section hangs
// below it: the session's and `ropewrap perceive`'s common geometry.
//
// The active section leaves the rod's front at B, read just below the rod (2d, at least 20 mm,
// under its lower edge): at the grasp point, ~0.2 m lower, a slanted section puts every spiral
// off by its slant. The fixed section leaves the rod's back `prewraps` + ½ turns before B, as
// the operator's drape lays it (planning::fixed_section_axial_m), and hangs straight down
// behind the rod (its centreline r + d/2 behind the axis) to where it is held. A clamp (the
// scenario's `hold: right_gripper` or `fixture`) holds it `clamp_below_rod_m` below the rod's
// lower edge; the wrap check leaves that section out of the height (perception/wrap_quality.hpp).
// Rod frame: planning/wrap_path.hpp's rod_frame of the rod estimate.

#include "core/result.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/estimates.hpp"
#include "perception/perception_config.hpp"

namespace ropewrap::control {

//! Rod-frame y of B on `frame`, whose sections are `sections` (perception::find_rope_sections).
//! Errors: perception::point_on_section's.
Result<double> departure_axial_m(const RgbdFrame& frame,
                                 const perception::RodEstimate& rod,
                                 const perception::RopeEstimate& rope,
                                 const perception::RopeSections& sections,
                                 const perception::PerceptionConfig& config);

//! Rod-frame y where the fixed section leaves the rod's back, from the unwrapped scene's frame
//! `first`. Errors: perception::find_rope_sections' and departure_axial_m's.
Result<double> fixed_section_axial_m(const RgbdFrame& first,
                                     const perception::RodEstimate& rod,
                                     const perception::RopeEstimate& rope,
                                     const perception::PerceptionConfig& config,
                                     int prewraps);

//! The fixed section's centreline behind the rod at rod-frame y `axial_m`, height `z_m` in the
//! rod frame (0: level with the axis, where it leaves the rod's back), in the world [m].
Eigen::Vector3d behind_rod(const perception::RodEstimate& rod,
                           const perception::RopeEstimate& rope,
                           double axial_m,
                           double z_m);

//! The clamp's section: from where it leaves the rod's back at `axial_m` straight down to the
//! clamp, `clamp_below_rod_m` below the rod's lower edge.
perception::HeldSection clamped_section(const perception::RodEstimate& rod,
                                        const perception::RopeEstimate& rope,
                                        double axial_m,
                                        double clamp_below_rod_m);

}  // namespace ropewrap::control
