#include "perception/estimates.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/units.hpp"

namespace ropewrap::perception {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json px(const cv::Point2f& p) { return {p.x, p.y}; }
template <std::size_t N>
nlohmann::json pxs(const std::array<cv::Point2f, N>& a) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : a) j.push_back(px(p));
  return j;
}
nlohmann::json matrix(const Pose& T) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) j.push_back(T.matrix()(r, c));
  }
  return j;
}
nlohmann::json section(const SectionPoint& s) {
  return {{"point_px", px(s.point_px)},
          {"point_m", vec(s.point_world)},
          {"from_depth", s.from_depth},
          {"extrapolated", s.extrapolated},
          {"line_length_mm", m_to_mm(s.line_length_m)},
          {"line_px_count", s.line_px.size()},
          {"end_px", s.line_px.empty() ? nlohmann::json() : px(cv::Point2f(s.line_px.back()))},
          {"end_m", vec(s.end_world)}};
}

}  // namespace

bool HueRange::contains(double h) const {
  return lo <= hi ? (h >= lo && h <= hi) : (h >= lo || h <= hi);
}

double HueRange::width() const { return lo <= hi ? hi - lo : hi + 180.0 - lo; }

std::string to_json(const CameraLocalisation& c) {
  nlohmann::json j = {{"source", c.source},
                      {"reprojection_error_px", c.reprojection_error_px},
                      {"T_world_camera", matrix(c.T_world_camera)}};
  if (c.source != "camera.yaml") j["marker_corners_px"] = pxs(c.marker_corners_px);
  return j.dump();
}

std::string to_json(const RodEstimate& r) {
  nlohmann::json j = {{"radius_mm", m_to_mm(r.radius_m)},
                      {"length_mm", m_to_mm(r.length_m)},
                      {"center_m", vec(r.center_world)},
                      {"axis", vec(r.axis_world)},
                      {"fit_rms_mm", m_to_mm(r.fit_rms_m)},
                      {"fit_points", r.fit_points},
                      {"icp_rms_mm", m_to_mm(r.icp_rms_m)},
                      {"hue", r.hue},
                      {"box_px", pxs(r.box_px)},
                      {"outline_px", pxs(r.outline_px)}};
  return j.dump();
}

std::string to_json(const RopeEstimate& r) {
  nlohmann::json j = {{"diameter_mm", m_to_mm(r.diameter_m)},
                      {"diameter_px", r.diameter_px},
                      {"diameter_px_on_rod", r.diameter_px_on_rod},
                      {"diameter_source", r.diameter_source},
                      {"hue_range", {r.hue.lo, r.hue.hi}},
                      {"hue_mean", r.hue_mean},
                      {"hue_sigma", r.hue_sigma},
                      {"rod_hue_mean", r.rod_hue_mean},
                      {"otsu_threshold", r.otsu_threshold},
                      {"rope_pixels", r.rope_pixels}};
  return j.dump();
}

std::string to_json(const GraspSelection& g) {
  nlohmann::json j = {{"l_gp_mm", m_to_mm(g.l_gp_m)}, {"active", section(g.active)}};
  j["fixed"] = g.fixed ? section(*g.fixed) : nlohmann::json(nullptr);
  if (!g.fixed) j["fixed_note"] = g.fixed_note;
  return j.dump();
}

std::string to_json(const WrapQuality& w) {
  nlohmann::json j = {{"height_px", w.height_px},
                      {"height_mm", m_to_mm(w.height_m)},
                      {"valley_px", px(w.valley_px)},
                      {"last_wrap_found", w.last_wrap_found},
                      {"rope_area_px", w.rope_area_px},
                      {"gap_area_px", w.gap_area_px},
                      {"q_a", w.q_a},
                      {"gap_mm", m_to_mm(w.gap_m)},
                      {"gap_rows", w.gap_rows},
                      {"crossed", w.crossed},
                      {"went_back", w.went_back}};
  if (w.crossed) j["crossing_note"] = w.crossing_note;
  return j.dump();
}

}  // namespace ropewrap::perception
