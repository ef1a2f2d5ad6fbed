#include "control/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include "planning/wrap_planner.hpp"

namespace ropewrap::control {
namespace {

struct Key {
  const char* name;
  std::function<void(ControllerConfig&, double)> set;  // value as written in the file
};

const std::vector<Key>& keys() {
  static const std::vector<Key> k = {
      {"K_PR_m_per_mm", [](ControllerConfig& c, double v) { c.K_PR_m_per_mm = v; }},
      {"K_Pa_m", [](ControllerConfig& c, double v) { c.K_Pa_m = v; }},
      {"t_R_rope_diameters", [](ControllerConfig& c, double v) { c.t_R_rope_diameters = v; }},
      {"t_a", [](ControllerConfig& c, double v) { c.t_a = v; }},
      {"q_a_zero", [](ControllerConfig& c, double v) { c.q_a_zero = v; }},
      {"crossed_max_q_a", [](ControllerConfig& c, double v) { c.crossed_max_q_a = v; }},
      {"steady_max_q_a", [](ControllerConfig& c, double v) { c.steady_max_q_a = v; }},
      {"bracket_resolution_rope_diameters",
       [](ControllerConfig& c, double v) { c.bracket_resolution_rope_diameters = v; }},
      {"sprung_gap_excess_rope_diameters",
       [](ControllerConfig& c, double v) { c.sprung_gap_excess_rope_diameters = v; }},
      {"R_retry_step_mm", [](ControllerConfig& c, double v) { c.R_retry_step_m = 1e-3 * v; }},
      {"a0_mm", [](ControllerConfig& c, double v) { c.a0_m = 1e-3 * v; }},
      {"R0_rod_radii", [](ControllerConfig& c, double v) { c.R0_rod_radii = v; }},
      {"R_min_rod_radii", [](ControllerConfig& c, double v) { c.R_min_rod_radii = v; }},
      {"a_min_mm", [](ControllerConfig& c, double v) { c.a_min_m = 1e-3 * v; }},
      {"a_max_mm", [](ControllerConfig& c, double v) { c.a_max_m = 1e-3 * v; }},
      {"a_unreachable_step_mm",
       [](ControllerConfig& c, double v) { c.a_unreachable_step_m = 1e-3 * v; }},
      {"Lprime_min_mm", [](ControllerConfig& c, double v) { c.lprime_min_m = 1e-3 * v; }},
      {"Lprime_max_mm", [](ControllerConfig& c, double v) { c.lprime_max_m = 1e-3 * v; }},
      {"collision_padding_mm",
       [](ControllerConfig& c, double v) { c.collision_padding_m = 1e-3 * v; }},
      {"max_wraps",
       [](ControllerConfig& c, double v) { c.max_wraps = static_cast<int>(std::lround(v)); }},
      {"hold_below_rod_mm", [](ControllerConfig& c, double v) { c.hold_below_rod_m = 1e-3 * v; }},
      {"hold_along_rod_mm", [](ControllerConfig& c, double v) { c.hold_along_rod_m = 1e-3 * v; }},
      {"repick_look_every_s", [](ControllerConfig& c, double v) { c.repick_look_every_s = v; }},
      {"repick_still_tolerance_mm",
       [](ControllerConfig& c, double v) { c.repick_still_tolerance_m = 1e-3 * v; }},
      {"repick_still_max_s", [](ControllerConfig& c, double v) { c.repick_still_max_s = v; }},
  };
  return k;
}

Status set_key(ControllerConfig& c,
               const std::string& source,
               const std::string& name,
               const std::string& text) {
  for (const Key& k : keys()) {
    if (name != k.name) continue;
    double v = 0;
    try {
      v = YAML::Load(text).as<double>();
    } catch (const YAML::Exception&) {
      return make_error(ErrorCode::kInvalidArgument,
                        source + ": " + name + " = '" + text + "', expected a number");
    }
    if (!std::isfinite(v)) {
      return make_error(ErrorCode::kInvalidArgument,
                        source + ": " + name + " = '" + text + "', expected a finite number");
    }
    k.set(c, v);
    return {};
  }
  return make_error(ErrorCode::kUnknownKey, source + ": unknown controller key '" + name + "'");
}

Status validate(const ControllerConfig& c, const std::string& source) {
  std::ostringstream bad;
  if (!(c.K_PR_m_per_mm > 0) || !(c.K_Pa_m > 0))
    bad << "gains K_PR_m_per_mm and K_Pa_m must be > 0; ";
  if (!(c.t_R_rope_diameters > 0)) bad << "t_R_rope_diameters must be > 0; ";
  if (!(c.t_a > 0 && c.t_a < 1)) bad << "t_a must lie in (0, 1); ";
  if (!(c.q_a_zero >= 0 && c.q_a_zero < 1)) bad << "q_a_zero must lie in [0, 1); ";
  if (!(c.crossed_max_q_a > 0 && c.crossed_max_q_a <= 1))
    bad << "crossed_max_q_a must lie in (0, 1]; ";
  if (!(c.steady_max_q_a > c.q_a_zero && c.steady_max_q_a <= 1))
    bad << "steady_max_q_a must lie in (q_a_zero, 1]; ";
  if (!(c.bracket_resolution_rope_diameters >= 0 && c.bracket_resolution_rope_diameters <= 2))
    bad << "bracket_resolution_rope_diameters must lie in [0, 2]; ";
  if (!(c.sprung_gap_excess_rope_diameters > 0))
    bad << "sprung_gap_excess_rope_diameters must be > 0; ";
  if (!(c.R_retry_step_m >= 0 && c.R_retry_step_m <= 0.02))
    bad << "R_retry_step_mm must lie in [0, 20]; ";
  if (!(c.R_min_rod_radii >= 1 && c.R_min_rod_radii <= c.R0_rod_radii && c.R0_rod_radii <= 3)) {
    bad << "expected 1 <= R_min_rod_radii <= R0_rod_radii <= 3; ";
  }
  if (!(c.a_min_m < c.a0_m && c.a0_m < c.a_max_m && c.a_max_m <= 0.1 && c.a_min_m >= -0.1)) {
    bad << "expected -100 <= a_min_mm < a0_mm < a_max_mm <= 100; ";
  }
  if (!(c.lprime_min_m > 0 && c.lprime_min_m <= c.lprime_max_m && c.lprime_max_m <= 0.15)) {
    bad << "expected 0 < Lprime_min_mm <= Lprime_max_mm <= 150; ";
  }
  if (!(c.collision_padding_m >= 0 && c.collision_padding_m <= 0.02))
    bad << "collision_padding_mm must lie in [0, 20]; ";
  if (c.max_wraps < 1 || c.max_wraps > 50) bad << "max_wraps must lie in [1, 50]; ";
  if (!(c.a_unreachable_step_m >= 0 && c.a_unreachable_step_m <= 0.02))
    bad << "a_unreachable_step_mm must lie in [0, 20]; ";
  if (!(c.hold_below_rod_m >= 0.01 && c.hold_below_rod_m <= 0.2))
    bad << "hold_below_rod_mm must lie in [10, 200]; ";
  if (!(c.hold_along_rod_m >= 0 && c.hold_along_rod_m <= 0.1))
    bad << "hold_along_rod_mm must lie in [0, 100]; ";
  if (!(c.repick_look_every_s >= 0.05 && c.repick_look_every_s <= 2))
    bad << "repick_look_every_s must lie in [0.05, 2]; ";
  if (!(c.repick_still_tolerance_m >= 0.0005 && c.repick_still_tolerance_m <= 0.02))
    bad << "repick_still_tolerance_mm must lie in [0.5, 20]; ";
  if (!(c.repick_still_max_s >= 0 && c.repick_still_max_s <= 30))
    bad << "repick_still_max_s must lie in [0, 30]; ";
  if (bad.str().empty()) return {};
  std::string m = bad.str();
  m.resize(m.size() - 2);
  return make_error(ErrorCode::kInvalidArgument, source + ": " + m);
}

}  // namespace

Result<ControllerConfig> load_controller_config(
    const std::filesystem::path& path, const std::map<std::string, std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return make_error(ErrorCode::kFileNotFound,
                      "controller config " + path.string() + " does not exist");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::kParseError, path.string() + ": " + e.what());
  }
  if (!root.IsMap())
    return make_error(ErrorCode::kParseError,
                      path.string() + ": expected a map of controller keys");
  ControllerConfig c;
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    if (!kv.second.IsScalar()) {
      return make_error(ErrorCode::kInvalidArgument,
                        path.string() + ": " + name + " must be a number");
    }
    if (Status s = set_key(c, path.string(), name, kv.second.Scalar()); !s) return s.error();
    seen.insert(name);
  }
  for (const Key& k : keys()) {
    if (!seen.count(k.name)) {
      return make_error(
          ErrorCode::kMissingKey,
          path.string() + ": controller key '" + std::string(k.name) + "' is missing");
    }
  }
  for (const auto& [name, text] : overrides) {
    if (Status s = set_key(c, "scenario controller", name, text); !s) return s.error();
  }
  if (Status s = validate(c, path.string() + (overrides.empty() ? "" : " + scenario overrides"));
      !s)
    return s.error();
  return c;
}

planning::WrapPlannerOptions planner_options(const ControllerConfig& config, double rod_radius_m) {
  planning::WrapPlannerOptions o;
  o.feasibility.lprime_max_m = config.lprime_max_m;
  o.feasibility.lprime_min_m = config.lprime_min_m;
  o.feasibility.radius_ceiling_m = config.R0_rod_radii * rod_radius_m;
  o.hold.below_rod_m = config.hold_below_rod_m;
  o.hold.along_rod_m = config.hold_along_rod_m;
  o.collision_padding_m = config.collision_padding_m;
  return o;
}

}  // namespace ropewrap::control
