#include "core/rope_properties.hpp"

#include <utility>

namespace ropewrap {
namespace {

// diameter [m], linear density [kg/m], EI [N m²], μ, κ_y [1/m], albedo; sources in
// docs/simulation.md ("Presets"). Length is the model default (0.7 m).
RopeProperties preset(
    double d, double rho, double ei, double mu, double ky, std::array<std::uint8_t, 3> rgb) {
  RopeProperties p;
  p.diameter_m = d;
  p.linear_density_kg_per_m = rho;
  p.bending_stiffness_Nm2 = ei;
  p.friction = mu;
  p.yield_curvature_per_m = ky;
  p.color_rgb = rgb;
  return p;
}

const std::vector<std::pair<std::string, RopeProperties>>& presets() {
  static const std::vector<std::pair<std::string, RopeProperties>> table{
      // Rope1, Bernat Softee Chunky
      {"yarn_light", preset(0.007, 0.00101, 2e-7, 0.6, 40.0, {{200, 30, 35}})},
      // Rope2, Loops & Threads Chenille Home
      {"yarn_heavy", preset(0.010, 0.0027, 8e-7, 0.8, 40.0, {{190, 25, 40}})},
      // Rope3, Everbilt 1/8 in.
      {"paracord", preset(0.0032, 0.0025, 1.25e-5, 0.4, 24.0, {{210, 35, 30}})},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& rope_preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, props] : presets()) n.push_back(name);
    return n;
  }();
  return names;
}

std::optional<RopeProperties> rope_preset(const std::string& name) {
  for (const auto& [n, props] : presets()) {
    if (n == name) return props;
  }
  return std::nullopt;
}

}  // namespace ropewrap
