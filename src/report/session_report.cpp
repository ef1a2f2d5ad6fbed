#include "report/session_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "report/html.hpp"

namespace ropewrap::report {
namespace {

using nlohmann::json;

json mm(const std::optional<double>& v) { return v ? json(1e3 * *v) : json(nullptr); }
double nan_or_mm(const std::optional<double>& v) { return v ? 1e3 * *v : std::nan(""); }

// The paper's per-step times (Table IV, i5-7500 + GTX 1050 Ti) [ms].
struct PaperTime {
  const char* step;
  double ms;
};
constexpr PaperTime kPaperTimes[] = {{"rod_estimation", 13200},
                                     {"rope_estimation", 1040},
                                     {"grasp_selection", 4450},
                                     {"motion_generation", 2300},
                                     {"feedback", 310}};
// The paper's total execution time of one wrap of Rod1 x Rope1 (§VI-D: its computation and
// the picking, wrapping and releasing motions on YuMi) [ms].
constexpr double kPaperWrapExecutionMs = 63933;

double mean(const std::vector<control::WrapRecord>& w, double control::WrapRecord::*field) {
  if (w.empty()) return 0;
  double s = 0;
  for (const auto& x : w) s += x.*field;
  return s / static_cast<double>(w.size());
}

//! The mean robot time of the wraps that recorded one [ms]; null when none did.
json mean_execution_ms(const std::vector<control::WrapRecord>& wraps) {
  double s = 0;
  int n = 0;
  for (const auto& w : wraps) {
    if (w.execution_s) s += *w.execution_s, ++n;
  }
  return n > 0 ? json(1e3 * s / n) : json(nullptr);
}

json timing(const control::SessionRecord& r) {
  return {{"rod_estimation", r.rod_ms},
          {"rope_estimation", r.rope_ms},
          {"grasp_selection", mean(r.wraps, &control::WrapRecord::grasp_ms)},
          {"motion_generation", mean(r.wraps, &control::WrapRecord::motion_ms)},
          {"feedback", mean(r.wraps, &control::WrapRecord::feedback_ms)},
          {"sim_wall_per_wrap", 1e3 * mean(r.wraps, &control::WrapRecord::sim_wall_s)},
          {"execution_per_wrap", mean_execution_ms(r.wraps)}};
}

}  // namespace

std::string result_json(const control::SessionRecord& r, const ScenarioTruth& t) {
  json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["converged"] = r.converged;
  j["wraps_to_converge"] = r.wraps_to_converge ? json(*r.wraps_to_converge) : json(nullptr);
  j["stop_reason"] = r.stop_reason;
  j["rod_estimate"] = {{"radius_mm", 1e3 * r.rod_radius_m},
                       {"length_mm", 1e3 * r.rod_length_m},
                       {"center_m", {r.rod_center_m.x(), r.rod_center_m.y(), r.rod_center_m.z()}},
                       {"axis", {r.rod_axis.x(), r.rod_axis.y(), r.rod_axis.z()}}};
  j["rope_estimate"] = {{"diameter_mm", 1e3 * r.rope_diameter_m},
                        {"diameter_px", r.rope_diameter_px},
                        {"hue_range", {r.hue_lo, r.hue_hi}}};
  j["wraps"] = json::array();
  for (const control::WrapRecord& w : r.wraps) {
    json jw = {{"index", w.index},
               {"advance_mm", 1e3 * w.advance_m},
               {"R_mm", 1e3 * w.radius_m},
               {"Lprime_mm", 1e3 * w.lprime_m},
               {"height_px", w.height_px},
               {"q_a", w.q_a},
               {"measured",
                {{"gap_mm", 1e3 * w.gap_m}, {"sag_mm", 1e3 * w.height_m}, {"crossed", w.crossed}}},
               {"unwrapped_before", w.unwrapped_before},
               {"execution_s", w.execution_s ? json(*w.execution_s) : json(nullptr)},
               {"note", w.note}};
    if (w.truth) {
      jw["truth"] = {{"gap_mm", mm(w.truth->gap_m)},
                     {"gap_at_front_mm", mm(w.truth->gap_at_front_m)},
                     {"sag_mm", mm(w.truth->sag_m)},
                     {"pitch_mm", mm(w.truth->pitch_m)},
                     {"winding_deg", w.truth->winding_rad * 180.0 / M_PI},
                     {"crossed", w.truth->crossed}};
    } else {
      jw["truth"] = nullptr;
    }
    j["wraps"].push_back(jw);
  }
  j["truth"] = {{"rod_radius_mm", 1e3 * t.rod_radius_m},
                {"rod_center_m", {t.rod_center_m.x(), t.rod_center_m.y(), t.rod_center_m.z()}},
                {"rod_axis", {t.rod_axis.x(), t.rod_axis.y(), t.rod_axis.z()}},
                {"rope_diameter_mm", 1e3 * t.rope_diameter_m}};
  j["timing_ms"] = timing(r);
  j["unwraps"] = r.unwraps;
  return j.dump(1);
}

std::string session_report_html(const control::SessionRecord& r, const ScenarioTruth& t) {
  std::ostringstream h;
  h.precision(4);
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ropewrap: "
    << html_escape(r.scenario)
    << "</"
       "title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1500px}table{border-"
       "collapse:collapse;margin:1em 0}"
       "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}th{background:#f3f3f3}"
       "figure{display:inline-block;margin:4px}img{max-width:460px}.plots "
       "svg{margin:6px}</style></head><body>\n";
  h << "<h1>ropewrap session: " << html_escape(r.scenario) << " (seed " << r.seed << ")</h1>\n";
  h << "<p><b>" << (r.converged ? "Converged" : "Not converged") << "</b>"
    << (r.wraps_to_converge ? " after " + std::to_string(*r.wraps_to_converge) + " wraps"
                            : std::string())
    << ". Stop reason: " << html_escape(r.stop_reason) << ". Unwraps: " << r.unwraps << ".</p>\n";
  h << "<table><tr><th>quantity</th><th>estimated</th><th>truth</th></tr>"
    << "<tr><td>rod radius [mm]</td><td>" << 1e3 * r.rod_radius_m << "</td><td>"
    << 1e3 * t.rod_radius_m << "</td></tr>"
    << "<tr><td>rod length [mm]</td><td>" << 1e3 * r.rod_length_m << "</td><td></td></tr>"
    << "<tr><td>rope diameter [mm]</td><td>" << 1e3 * r.rope_diameter_m << "</td><td>"
    << 1e3 * t.rope_diameter_m << "</td></tr></table>\n";

  std::vector<double> a, R, qa, h_meas, h_true, g_meas, g_true;
  for (const auto& w : r.wraps) {
    a.push_back(1e3 * w.advance_m);
    R.push_back(1e3 * w.radius_m);
    qa.push_back(w.q_a);
    h_meas.push_back(1e3 * w.height_m);
    g_meas.push_back(1e3 * w.gap_m);
    h_true.push_back(w.truth ? nan_or_mm(w.truth->sag_m) : std::nan(""));
    g_true.push_back(w.truth ? nan_or_mm(w.truth->gap_at_front_m) : std::nan(""));
  }
  h << "<h2>Parameters and feedback per wrap</h2><div class=\"plots\">"
    << svg_line_plot("advance a", "mm", {{"a", "#1f77b4", a}})
    << svg_line_plot("spiral radius R", "mm", {{"R", "#d62728", R}})
    << svg_line_plot("gap ratio q_a", "", {{"q_a", "#2ca02c", qa}})
    << svg_line_plot("height h vs true sag",
                     "mm",
                     {{"measured", "#9467bd", h_meas}, {"truth", "#7f7f7f", h_true}})
    << svg_line_plot("gap vs true front gap",
                     "mm",
                     {{"measured", "#ff7f0e", g_meas}, {"truth", "#7f7f7f", g_true}})
    << "</div>\n";

  h << "<h2>Wraps</h2><table><tr><th>wrap</th><th>a [mm]</th><th>R [mm]</th><th>L′ [mm]</th><th>h "
       "[mm]</th>"
       "<th>q_a</th><th>gap [mm]</th><th>true sag [mm]</th><th>true gap [mm]</th><th>crossed "
       "(meas/true)</th>"
       "<th>grasp [ms]</th><th>motion [ms]</th><th>feedback [ms]</th><th>robot time "
       "[s]</th><th>sim wall [s]</th>"
       "<th>controller</th></tr>\n";
  for (const auto& w : r.wraps) {
    h << "<tr><td>" << w.index << (w.unwrapped_before ? " (unwrapped)" : "") << "</td><td>"
      << 1e3 * w.advance_m << "</td><td>" << 1e3 * w.radius_m << "</td><td>" << 1e3 * w.lprime_m
      << "</td><td>" << 1e3 * w.height_m << "</td><td>" << w.q_a << "</td><td>" << 1e3 * w.gap_m
      << "</td><td>" << (w.truth && w.truth->sag_m ? std::to_string(1e3 * *w.truth->sag_m) : "")
      << "</td><td>"
      << (w.truth && w.truth->gap_at_front_m ? std::to_string(1e3 * *w.truth->gap_at_front_m) : "")
      << "</td><td>" << (w.crossed ? "yes" : "no") << " / "
      << (w.truth ? (w.truth->crossed ? "yes" : "no") : "") << "</td><td>" << w.grasp_ms
      << "</td><td>" << w.motion_ms << "</td><td>" << w.feedback_ms << "</td><td>"
      << (w.execution_s ? std::to_string(*w.execution_s) : "") << "</td><td>" << w.sim_wall_s
      << "</td><td style=\"text-align:left\">" << html_escape(w.note) << "</td></tr>\n";
  }
  h << "</table>\n";

  const json tm = timing(r);
  h << "<h2>Timing</h2><table><tr><th>step</th><th>ropewrap [ms]</th><th>paper "
       "[ms]</th><th>speed-up</th></tr>\n";
  for (const PaperTime& p : kPaperTimes) {
    const double ours = tm.at(p.step).get<double>();
    h << "<tr><td>" << p.step << "</td><td>" << ours << "</td><td>" << p.ms << "</td><td>"
      << (ours > 0 ? p.ms / ours : 0) << "×</td></tr>\n";
  }
  if (tm.at("execution_per_wrap").is_number()) {
    // the paper's figure is its computation and its motions together: so is this row
    const double ours = tm.at("execution_per_wrap").get<double>() +
                        tm.at("grasp_selection").get<double>() +
                        tm.at("motion_generation").get<double>() + tm.at("feedback").get<double>();
    h << "<tr><td>one wrap's execution (computation + the robot's time for its motions)</td><td>"
      << ours << "</td><td>" << kPaperWrapExecutionMs << " (Rod1 × Rope1)</td><td>"
      << kPaperWrapExecutionMs / ours << "×</td></tr>\n";
  }
  h << "<tr><td>simulated wrap (wall)</td><td>" << tm.at("sim_wall_per_wrap").get<double>()
    << "</td><td></td><td></td></tr></table>\n";

  h << "<h2>Frames</h2>\n<figure><img src=\"initial/color.png\" "
       "alt=\"initial\"><figcaption>initial drape (rod and "
       "rope estimated here)</figcaption></figure>\n";
  for (const auto& w : r.wraps) {
    const std::string d = control::wrap_frame_name(w.index);
    h << "<div><figure><img src=\"" << d << "/color.png\" alt=\"" << d
      << "\"><figcaption>after wrap " << w.index << "</figcaption></figure><figure><img src=\"" << d
      << "/debug/wrap_overlay.png\" alt=\"" << d
      << " overlay\"><figcaption>wrap quality overlay (valley, last wrap, "
         "gap)</figcaption></figure></div>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace ropewrap::report
