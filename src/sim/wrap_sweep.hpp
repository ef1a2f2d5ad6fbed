#pragma once
// The physics acceptance sweep (issue "Foundation and the simulated world", part C): settled
// axial gap and sag after one scripted wrap from a one-pre-wrap start, over presets × rods ×
// advances, and the criteria read off it. `ropewrap sim-sweep` prints it and writes it into
// docs/simulation.md; the tests run a few cases of it.

#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "core/scenario.hpp"
#include "sim/scripted_wrap.hpp"
#include "sim/sim_options.hpp"

namespace ropewrap::sim {

struct SweepCase {
  std::string preset{"yarn_light"};
  double rod_radius_m{0.021};
  double advance_m{0.0};
  double spiral_radius_m{0.021};  //!< R
  double lprime_m{0.06};          //!< L′
};

struct SweepRun {
  SweepCase c;
  bool ok{false};
  ErrorCode error_code{ErrorCode::kSimulationError};  //!< when !ok
  std::string error;                                  //!< when !ok
  WrapMetrics metrics;
  double rope_diameter_m{0};
  double rope_length_m{0};
  double real_time_factor{0};
  double wall_s{0};
};

//! The paper-like scenario of a sweep case: rod centre (0.45, −0.04, 0.40) m along world y,
//! camera as the paper scenarios, one pre-wrap, the preset's properties, and a rope that leaves
//! as much past the grasp point (R = r, L′ = 60 mm) as the preset's rope does on the 21 mm rod:
//! rods are compared with the same tail (on the 17 mm rod, 0.7 m would leave 67.5 mm more).
//! The rope is sized with the default SimOptions' layout (segment length, fixed section).
Result<Scenario> sweep_scenario(const std::string& preset, double rod_radius_m);

//! One case: build, run the scripted wrap, measure. Never fails as a call: a failed run is a
//! SweepRun with ok = false and the error (rope lost, instability) recorded.
SweepRun run_sweep_case(const SweepCase& c,
                        const SimOptions& options = {},
                        const WrapScript& script = {});

//! Runs all cases on `jobs` threads (results in input order).
std::vector<SweepRun> run_sweep(const std::vector<SweepCase>& cases,
                                int jobs,
                                const SimOptions& options = {},
                                const WrapScript& script = {});

//! Knee of one preset on one rod: the largest sampled a* with gap(a*) ≤ 0.1 d, gap
//! non-decreasing over [a*, a* + 30 mm] (within `tolerance_m`) and gap(a* + 20 mm) ≥ 0.5 d;
//! gaps between samples are interpolated linearly. nullopt when no sample qualifies.
std::optional<double> knee_advance(const std::vector<SweepRun>& runs_of_one_preset_and_rod,
                                   double tolerance_m);

//! Markdown: the gap table, the sag table, knees and the verdict on criteria C.1–C.4.
std::string sweep_report_markdown(const std::vector<SweepRun>& runs, double tolerance_m);

}  // namespace ropewrap::sim
