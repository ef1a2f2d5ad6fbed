#pragma once
// Generated scenario variants: scenes the team has not tuned on, for checking that the session
// converges beyond the six paper scenarios (issue 5).
//
// A variant keeps the paper scenarios' layout (rod cantilevered at (0.45, -0.04, 0.40) m, 120 mm
// long, free end toward +y; camera facing it) and draws from a seeded generator: the rod's radius
// and yaw, the rod's and the rope's colours (from palettes whose hues lie at least 40 degrees
// apart), the camera's position and aim point, and the rope preset (cycling yarn_light,
// yarn_heavy, paracord with the index). Same seed and index, same variant.

#include <cstdint>
#include <string>

namespace ropewrap {

struct VariantRanges {
  //! the paper's rods are 17 and 21 mm; above 24 mm no spiral is feasible for the YuMi's left
  //! arm at L' <= 60 mm (its gripper housing meets the rod near theta = 355 deg)
  double rod_radius_mm_min{15};
  double rod_radius_mm_max{21};
  double rod_yaw_deg_max{3};        //!< |yaw| about world z
  double camera_shift_m_max{0.04};  //!< per axis, of the camera's position (upward only in z)
  double aim_shift_m_max{0.02};     //!< per axis, of its look-at point
};

//! Variant `index` (0, 1, ...) of generator `seed` as scenario YAML (parse_scenario accepts it);
//! its name is `variant_<seed>_<index>`, its scenario seed `seed * 1000 + index`, and a comment
//! line lists what was drawn.
std::string variant_scenario_yaml(std::uint64_t seed, int index, const VariantRanges& ranges = {});

}  // namespace ropewrap
