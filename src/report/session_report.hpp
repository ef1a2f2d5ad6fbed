#pragma once
// What a session leaves for people and scripts: result.json exactly per DESIGN §3.3 (plus a
// few keys), and report.html — the last turn's verdict by the truth (tight or not, against the
// acceptance's tolerances in rope diameters) and how many wraps perception agreed with it on,
// inline-SVG plots of a, R, q_a and h per wrap, measured vs truth, a table per wrap, the timing
// table beside the paper's (Table IV), and per wrap its images with overlays (and the drape laid
// again before it, after an unwrap). The page has no scripts and needs no network.

#include <Eigen/Core>
#include <string>

#include "control/session_record.hpp"

namespace ropewrap::report {

//! The scenario's ground truth (the simulator's; evaluation only).
struct ScenarioTruth {
  double rod_radius_m{0};
  double rod_length_m{0};
  Eigen::Vector3d rod_center_m{0, 0, 0};
  Eigen::Vector3d rod_axis{0, 1, 0};
  double rope_diameter_m{0};
};

//! DESIGN §3.3's result.json.
std::string result_json(const control::SessionRecord& record, const ScenarioTruth& truth);

//! report.html. Per wrap it shows `wrap_NN/color.png` and `wrap_NN/debug/wrap_overlay.png`, and
//! `wrap_NN_unwrapped/color.png` for a wrap after an unwrap (paths relative to the page), and the
//! initial frame `initial/color.png`.
std::string session_report_html(const control::SessionRecord& record, const ScenarioTruth& truth);

}  // namespace ropewrap::report
