#pragma once
// Physical properties of a rope (deformable linear object) and the three presets that stand for
// the paper's ropes. Where each number comes from is written in docs/simulation.md; a scenario
// may override any of them key by key. SI units throughout.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ropewrap {

struct RopeProperties {
  double diameter_m{0.007};               //!< [m]
  double linear_density_kg_per_m{0.001};  //!< [kg/m]
  double bending_stiffness_Nm2{2e-7};     //!< EI [N m²]
  double friction{0.6};                   //!< Coulomb μ rope–rod and rope–rope
  //! κ_y: elastic bending limit of the frictional couple [1/m]
  double yield_curvature_per_m{40.0};
  double length_m{0.7};                                  //!< total length [m]
  std::array<std::uint8_t, 3> color_rgb{{200, 30, 30}};  //!< albedo, sRGB 0–255
};

//! Names of the presets: "yarn_light", "yarn_heavy", "paracord".
const std::vector<std::string>& rope_preset_names();

//! The preset of that name, or nullopt for an unknown name.
std::optional<RopeProperties> rope_preset(const std::string& name);

}  // namespace ropewrap
