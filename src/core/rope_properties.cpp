#include "core/rope_properties.hpp"

namespace ropewrap {

const std::vector<std::string>& rope_preset_names() {
  static const std::vector<std::string> names{"yarn_light", "yarn_heavy", "paracord"};
  return names;
}

std::optional<RopeProperties> rope_preset(const std::string& name) {
  RopeProperties p;
  if (name == "yarn_light") {  // Rope1: Bernat Softee Chunky (docs/simulation.md)
    p.diameter_m = 0.007;
    p.linear_density_kg_per_m = 0.00101;
    p.bending_stiffness_Nm2 = 2e-7;
    p.friction = 0.6;
    p.yield_curvature_per_m = 40.0;
    p.color_rgb = {{200, 30, 35}};
    return p;
  }
  if (name == "yarn_heavy") {  // Rope2: Loops & Threads Chenille Home
    p.diameter_m = 0.010;
    p.linear_density_kg_per_m = 0.0027;
    p.bending_stiffness_Nm2 = 4e-7;
    p.friction = 0.8;
    p.yield_curvature_per_m = 40.0;
    p.color_rgb = {{190, 25, 40}};
    return p;
  }
  if (name == "paracord") {  // Rope3: Everbilt 1/8 in. paracord
    p.diameter_m = 0.0032;
    p.linear_density_kg_per_m = 0.0025;
    p.bending_stiffness_Nm2 = 1.25e-5;
    p.friction = 0.4;
    p.yield_curvature_per_m = 30.0;
    p.color_rgb = {{210, 35, 30}};
    return p;
  }
  return std::nullopt;
}

}  // namespace ropewrap
