#include "control/session_record.hpp"

#include <nlohmann/json.hpp>

namespace ropewrap::control {
namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
std::optional<double> opt_in(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}
json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vec_in(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

json truth_json(const TruthSample& t) {
  return {{"gap_m", opt(t.gap_m)},
          {"gap_at_front_m", opt(t.gap_at_front_m)},
          {"sag_m", opt(t.sag_m)},
          {"pitch_m", opt(t.pitch_m)},
          {"winding_rad", t.winding_rad},
          {"crossed", t.crossed}};
}

TruthSample truth_in(const json& j) {
  TruthSample t;
  t.gap_m = opt_in(j.at("gap_m"));
  t.gap_at_front_m = opt_in(j.at("gap_at_front_m"));
  t.sag_m = opt_in(j.at("sag_m"));
  t.pitch_m = opt_in(j.at("pitch_m"));
  t.winding_rad = j.at("winding_rad").get<double>();
  t.crossed = j.at("crossed").get<bool>();
  return t;
}

}  // namespace

std::string wrap_frame_name(int n) {
  return std::string(n < 10 ? "wrap_0" : "wrap_") + std::to_string(n);
}

std::string session_to_json(const SessionRecord& r) {
  json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["finished"] = r.finished;
  j["converged"] = r.converged;
  j["wraps_to_converge"] = r.wraps_to_converge ? json(*r.wraps_to_converge) : json(nullptr);
  j["stop_reason"] = r.stop_reason;
  j["rod"] = {{"radius_m", r.rod_radius_m},
              {"length_m", r.rod_length_m},
              {"center_m", vec(r.rod_center_m)},
              {"axis", vec(r.rod_axis)},
              {"ms", r.rod_ms}};
  j["rope"] = {{"diameter_m", r.rope_diameter_m},
               {"diameter_px", r.rope_diameter_px},
               {"hue_range", {r.hue_lo, r.hue_hi}},
               {"ms", r.rope_ms}};
  j["feedback"] = {{"radius_m", r.feedback.radius_m},
                   {"advance_m", r.feedback.advance_m},
                   {"q_a_prev", opt(r.feedback.q_a_prev)},
                   {"advance_stopped", r.feedback.advance_stopped},
                   {"advance_open_m", opt(r.feedback.advance_open_m)},
                   {"advance_back_m", opt(r.feedback.advance_back_m)},
                   {"advance_reach_m", opt(r.feedback.advance_reach_m)},
                   {"advance_bracket_radius_m", opt(r.feedback.advance_bracket_radius_m)},
                   {"radius_min_asked", r.feedback.radius_min_asked}};
  j["wraps_since_unwrap"] = r.wraps_since_unwrap;
  j["unwraps"] = r.unwraps;
  j["captures"] = r.captures;
  j["wraps"] = json::array();
  for (const WrapRecord& w : r.wraps) {
    json jw = {{"index", w.index},
               {"advance_m", w.advance_m},
               {"radius_m", w.radius_m},
               {"lprime_m", w.lprime_m},
               {"axial_origin_m", w.axial_origin_m},
               {"height_px", w.height_px},
               {"height_m", w.height_m},
               {"q_a", w.q_a},
               {"gap_m", w.gap_m},
               {"crossed", w.crossed},
               {"went_back", w.went_back},
               {"sprung", w.sprung},
               {"grasp_ms", w.grasp_ms},
               {"motion_ms", w.motion_ms},
               {"feedback_ms", w.feedback_ms},
               {"sim_wall_s", w.sim_wall_s},
               {"execution_s", opt(w.execution_s)},
               {"unwrapped_before", w.unwrapped_before},
               {"pairs_rejected", w.pairs_rejected},
               {"note", w.note}};
    jw["truth"] = w.truth ? truth_json(*w.truth) : json(nullptr);
    j["wraps"].push_back(jw);
  }
  return j.dump(1);
}

Result<SessionRecord> session_from_json(const std::string& text) {
  try {
    const json j = json::parse(text);
    SessionRecord r;
    r.scenario = j.at("scenario").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.finished = j.at("finished").get<bool>();
    r.converged = j.at("converged").get<bool>();
    if (!j.at("wraps_to_converge").is_null())
      r.wraps_to_converge = j.at("wraps_to_converge").get<int>();
    r.stop_reason = j.at("stop_reason").get<std::string>();
    const json& rod = j.at("rod");
    r.rod_radius_m = rod.at("radius_m").get<double>();
    r.rod_length_m = rod.at("length_m").get<double>();
    r.rod_center_m = vec_in(rod.at("center_m"));
    r.rod_axis = vec_in(rod.at("axis"));
    r.rod_ms = rod.at("ms").get<double>();
    const json& rope = j.at("rope");
    r.rope_diameter_m = rope.at("diameter_m").get<double>();
    r.rope_diameter_px = rope.at("diameter_px").get<double>();
    r.hue_lo = rope.at("hue_range").at(0).get<double>();
    r.hue_hi = rope.at("hue_range").at(1).get<double>();
    r.rope_ms = rope.at("ms").get<double>();
    const json& fb = j.at("feedback");
    r.feedback.radius_m = fb.at("radius_m").get<double>();
    r.feedback.advance_m = fb.at("advance_m").get<double>();
    r.feedback.q_a_prev = opt_in(fb.at("q_a_prev"));
    r.feedback.advance_stopped = fb.at("advance_stopped").get<bool>();
    r.feedback.advance_open_m = opt_in(fb.at("advance_open_m"));
    r.feedback.advance_back_m = opt_in(fb.at("advance_back_m"));
    // absent in the session files of the version before it: no reach found
    if (fb.contains("advance_reach_m"))
      r.feedback.advance_reach_m = opt_in(fb.at("advance_reach_m"));
    // absent before the bracket kept its R: on_radius_used takes the R asked for it
    if (fb.contains("advance_bracket_radius_m"))
      r.feedback.advance_bracket_radius_m = opt_in(fb.at("advance_bracket_radius_m"));
    // absent in the session files of the version before it: not asked
    if (fb.contains("radius_min_asked"))
      r.feedback.radius_min_asked = fb.at("radius_min_asked").get<bool>();
    r.wraps_since_unwrap = j.at("wraps_since_unwrap").get<int>();
    r.unwraps = j.at("unwraps").get<int>();
    r.captures = j.at("captures").get<int>();
    for (const json& jw : j.at("wraps")) {
      WrapRecord w;
      w.index = jw.at("index").get<int>();
      w.advance_m = jw.at("advance_m").get<double>();
      w.radius_m = jw.at("radius_m").get<double>();
      w.lprime_m = jw.at("lprime_m").get<double>();
      w.axial_origin_m = jw.at("axial_origin_m").get<double>();
      w.height_px = jw.at("height_px").get<double>();
      w.height_m = jw.at("height_m").get<double>();
      w.q_a = jw.at("q_a").get<double>();
      w.gap_m = jw.at("gap_m").get<double>();
      w.crossed = jw.at("crossed").get<bool>();
      w.went_back = jw.at("went_back").get<bool>();
      w.sprung = jw.at("sprung").get<bool>();
      w.grasp_ms = jw.at("grasp_ms").get<double>();
      w.motion_ms = jw.at("motion_ms").get<double>();
      w.feedback_ms = jw.at("feedback_ms").get<double>();
      w.sim_wall_s = jw.at("sim_wall_s").get<double>();
      if (jw.contains("execution_s"))
        w.execution_s = opt_in(jw.at("execution_s"));  // absent before it
      w.unwrapped_before = jw.at("unwrapped_before").get<bool>();
      w.pairs_rejected = jw.at("pairs_rejected").get<int>();
      w.note = jw.at("note").get<std::string>();
      if (!jw.at("truth").is_null()) w.truth = truth_in(jw.at("truth"));
      r.wraps.push_back(w);
    }
    return r;
  } catch (const std::exception& e) {
    return make_error(ErrorCode::kParseError, std::string("session file: ") + e.what());
  }
}

}  // namespace ropewrap::control
