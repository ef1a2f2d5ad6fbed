#include "report/session_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/count_text.hpp"
#include "report/acceptance.hpp"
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

//! "0.06 mm (0.01 d)": a length [m] in mm and in rope diameters `d`.
std::string mm_and_d(double v, double d) {
  return fixed_text(1e3 * v, 2) + " mm (" + fixed_text(v / d, 2) + " d)";
}

//! What the truth says of the last wrap, against the acceptance's tolerances.
std::string last_wrap_verdict(const control::WrapRecord& w, double d) {
  if (!w.truth) return "";
  const control::TruthSample& t = *w.truth;
  std::ostringstream o;
  o << "<p>The last turn (wrap " << w.index << ") by the simulator's truth: gap "
    << (t.gap_at_front_m ? mm_and_d(*t.gap_at_front_m, d) : std::string("unknown"))
    << " at the front and " << (t.gap_m ? mm_and_d(*t.gap_m, d) : std::string("unknown"))
    << " over the turn, sag " << (t.sag_m ? mm_and_d(*t.sag_m, d) : std::string("unknown")) << ", "
    << (t.crossed ? "crossed" : "no crossing") << ": <b>"
    << (tight_by_truth(w, d) ? "tight" : "not tight") << "</b> (gap at most "
    << fixed_text(kTightGapRopeDiameters, 1) << " d, sag at most "
    << fixed_text(kTightSagRopeDiameters, 1) << " d, no crossing).</p>\n";
  return o.str();
}

//! "<figure>…</figure>" of `dir`/`file` with `caption`.
std::string figure(const std::string& dir, const std::string& file, const std::string& caption) {
  return "<figure><img src=\"" + dir + "/" + file + "\" alt=\"" + dir + " " + file +
         "\"><figcaption>" + caption + "</figcaption></figure>";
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
                {"rod_length_mm", 1e3 * t.rod_length_m},
                {"rope_diameter_mm", 1e3 * t.rope_diameter_m}};
  j["timing_ms"] = timing(r);
  j["unwraps"] = r.unwraps;
  return j.dump(1);
}

std::string session_report_html(const control::SessionRecord& r, const ScenarioTruth& t) {
  const double d = t.rope_diameter_m;
  std::ostringstream h;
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
    << (r.wraps_to_converge
            ? " after " + count_text(static_cast<std::size_t>(*r.wraps_to_converge), "wrap")
            : std::string())
    << ". Stop reason: " << html_escape(r.stop_reason) << ". Unwraps: " << r.unwraps << ".</p>\n";
  int with_truth = 0, agreeing = 0;
  for (const auto& w : r.wraps) {
    with_truth += w.truth.has_value();
    agreeing += agrees_with_truth(w, d);
  }
  if (!r.wraps.empty()) h << last_wrap_verdict(r.wraps.back(), d);
  if (with_truth > 0) {
    h << "<p>Perception's gap and h within " << fixed_text(kAgreeRopeDiameters, 1)
      << " d of the truth on " << agreeing << " of " << with_truth << " wraps.</p>\n";
  }
  h << "<table><tr><th>quantity</th><th>estimated</th><th>truth</th></tr>"
    << "<tr><td>rod radius [mm]</td><td>" << fixed_text(1e3 * r.rod_radius_m, 2) << "</td><td>"
    << fixed_text(1e3 * t.rod_radius_m, 2) << "</td></tr>"
    << "<tr><td>rod length [mm]</td><td>" << fixed_text(1e3 * r.rod_length_m, 1) << "</td><td>"
    << fixed_text(1e3 * t.rod_length_m, 1) << "</td></tr>"
    << "<tr><td>rope diameter [mm]</td><td>" << fixed_text(1e3 * r.rope_diameter_m, 2)
    << "</td><td>" << fixed_text(1e3 * d, 2) << "</td></tr></table>\n";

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
       "[mm]</th><th>q_a</th><th>gap [mm]</th><th>true sag [mm]</th><th>true gap at the front "
       "[mm]</th><th>true gap over the turn [mm]</th><th>crossed (meas/true)</th><th>agrees "
       "with the truth</th><th>grasp [ms]</th><th>motion [ms]</th><th>feedback "
       "[ms]</th><th>robot time [s]</th><th>sim wall [s]</th><th>controller</th></tr>\n";
  for (const auto& w : r.wraps) {
    const bool truth = w.truth.has_value();
    h << "<tr><td>" << w.index << (w.unwrapped_before ? " (unwrapped)" : "") << "</td><td>"
      << fixed_text(1e3 * w.advance_m, 2) << "</td><td>" << fixed_text(1e3 * w.radius_m, 1)
      << "</td><td>" << fixed_text(1e3 * w.lprime_m, 0) << "</td><td>"
      << fixed_text(1e3 * w.height_m, 2) << "</td><td>" << fixed_text(w.q_a, 3) << "</td><td>"
      << fixed_text(1e3 * w.gap_m, 2) << "</td><td>"
      << (truth ? fixed_text(nan_or_mm(w.truth->sag_m), 2) : "") << "</td><td>"
      << (truth ? fixed_text(nan_or_mm(w.truth->gap_at_front_m), 2) : "") << "</td><td>"
      << (truth ? fixed_text(nan_or_mm(w.truth->gap_m), 2) : "") << "</td><td>"
      << (w.crossed ? "yes" : "no") << " / " << (truth ? (w.truth->crossed ? "yes" : "no") : "")
      << "</td><td>" << (truth ? (agrees_with_truth(w, d) ? "yes" : "no") : "") << "</td><td>"
      << fixed_text(w.grasp_ms, 1) << "</td><td>" << fixed_text(w.motion_ms, 1) << "</td><td>"
      << fixed_text(w.feedback_ms, 1) << "</td><td>"
      << (w.execution_s ? fixed_text(*w.execution_s, 1) : "") << "</td><td>"
      << fixed_text(w.sim_wall_s, 1) << "</td><td style=\"text-align:left\">" << html_escape(w.note)
      << "</td></tr>\n";
  }
  h << "</table>\n";

  const json tm = timing(r);
  h << "<h2>Timing</h2><table><tr><th>step</th><th>ropewrap [ms]</th><th>paper "
       "[ms]</th><th>speed-up</th></tr>\n";
  for (const PaperTime& p : kPaperTimes) {
    const double ours = tm.at(p.step).get<double>();
    h << "<tr><td>" << p.step << "</td><td>" << fixed_text(ours, 1) << "</td><td>"
      << fixed_text(p.ms, 0) << "</td><td>" << (ours > 0 ? fixed_text(p.ms / ours, 1) : "")
      << "×</td></tr>\n";
  }
  if (tm.at("execution_per_wrap").is_number()) {
    // the paper's figure is its computation and its motions together: so is this row
    const double ours = tm.at("execution_per_wrap").get<double>() +
                        tm.at("grasp_selection").get<double>() +
                        tm.at("motion_generation").get<double>() + tm.at("feedback").get<double>();
    h << "<tr><td>one wrap's execution (computation + the robot's time for its motions)</td><td>"
      << fixed_text(ours, 0) << "</td><td>" << fixed_text(kPaperWrapExecutionMs, 0)
      << " (Rod1 × Rope1)</td><td>" << fixed_text(kPaperWrapExecutionMs / ours, 1)
      << "×</td></tr>\n";
  }
  h << "<tr><td>simulated wrap (wall)</td><td>"
    << fixed_text(tm.at("sim_wall_per_wrap").get<double>(), 0) << "</td><td></td><td></td></tr>"
    << "</table>\n";

  h << "<h2>Frames</h2>\n"
    << figure("initial", "color.png", "initial drape (rod and rope estimated here)") << "\n";
  for (const auto& w : r.wraps) {
    const std::string dir = control::wrap_frame_name(w.index);
    h << "<div>";
    if (w.unwrapped_before) {
      h << figure(dir + "_unwrapped",
                  "color.png",
                  "before wrap " + std::to_string(w.index) + ": the rope laid back on its drape");
    }
    h << figure(dir, "color.png", "after wrap " + std::to_string(w.index))
      << figure(dir, "debug/wrap_overlay.png", "wrap quality overlay (valley, last wrap, gap)")
      << "</div>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace ropewrap::report
