#include "perception/grasp_selection.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/units.hpp"
#include "perception/detail/principal_axes.hpp"
#include "perception/rope_estimation.hpp"
#include "perception/skeleton.hpp"

namespace ropewrap::perception {
namespace {

//! Image row of the rod's lower outline at column u.
float lower_edge_v(const RodEstimate& rod, float u) {
  const cv::Point2f a = rod.outline_px[3], b = rod.outline_px[2];
  const float t = std::abs(b.x - a.x) < 1e-3f ? 0.f : (u - a.x) / (b.x - a.x);
  return a.y + t * (b.y - a.y);
}

//! Rope plane and the geometry to place line pixels in 3-D.
struct RopePlane {
  Eigen::Vector3d normal;  //!< horizontal, perpendicular to the rod axis, toward the camera
  Eigen::Vector3d point;   //!< on the plane
  Eigen::Vector3d down;    //!< world -z made perpendicular to the rod axis
};

RopePlane rope_plane(const RodEstimate& rod, const RopeEstimate& rope) {
  const Eigen::Vector3d u = rod.axis_world.normalized();
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  down = (down - down.dot(u) * u).normalized();
  Eigen::Vector3d toward = rod.T_world_camera.translation() - rod.center_world;
  toward = (toward - toward.dot(u) * u - toward.dot(down) * down).normalized();
  return {toward, rod.center_world + (rod.radius_m + 0.5 * rope.diameter_m) * toward, down};
}

struct Placed {
  Eigen::Vector3d p;
  bool from_depth;
};

//! 3-D points of a line's pixels: each on the ray through the line smoothed over +-7 pixels
//! (an 8-connected skeleton zig-zags by a pixel, ~3 % of extra length), at the rope plane
//! shifted by the line's depth offset from it (a running median over +-15 pixels of the valid
//! depths, which keeps per-pixel depth noise out of the arc length); on the plane where no
//! depth is.
std::vector<Placed> place_line(const RgbdFrame& frame,
                               const Pose& T_world_camera,
                               const RopePlane& plane,
                               const RopeEstimate& rope,
                               const std::vector<cv::Point>& line,
                               double tolerance) {
  const Eigen::Vector3d o = T_world_camera.translation();
  const std::size_t n = line.size();
  std::vector<Eigen::Vector3d> rays(n);
  std::vector<double> offset(n, std::nan(""));
  constexpr int kSmooth = 7;
  for (std::size_t i = 0; i < n; ++i) {
    cv::Point2d mean(0, 0);
    int count = 0;
    for (std::size_t k = i > kSmooth ? i - kSmooth : 0; k < std::min(n, i + kSmooth + 1); ++k)
      mean += cv::Point2d(line[k]), ++count;
    mean /= count;
    rays[i] =
        (T_world_camera.linear() * frame.intrinsics.unproject(mean.x, mean.y, 1.0)).normalized();
    const double z = frame.depth_m(line[i].x, line[i].y);
    if (z <= 0) continue;
    const Eigen::Vector3d centre =
        T_world_camera * frame.intrinsics.unproject(line[i].x, line[i].y, z) +
        0.5 * rope.diameter_m * rays[i];
    const double d = plane.normal.dot(centre - plane.point);
    if (std::abs(d) < tolerance) offset[i] = d;
  }
  constexpr int kHalfWindow = 15;
  std::vector<Placed> out(n);
  std::vector<double> window;
  for (std::size_t i = 0; i < n; ++i) {
    window.clear();
    for (std::size_t k = i > kHalfWindow ? i - kHalfWindow : 0;
         k < std::min(n, i + kHalfWindow + 1);
         ++k) {
      if (!std::isnan(offset[k])) window.push_back(offset[k]);
    }
    double d = 0;
    if (!window.empty()) {
      std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
      d = window[window.size() / 2];
    }
    const Eigen::Vector3d q = plane.point + d * plane.normal;
    const double t = plane.normal.dot(q - o) / plane.normal.dot(rays[i]);
    out[i] = {o + t * rays[i], !window.empty()};
  }
  return out;
}

//! Walks `line` (pixels from the rod downward) to arc length l below the rod's lower edge.
SectionPoint point_along(const RgbdFrame& frame,
                         const RodEstimate& rod,
                         const RopeEstimate& rope,
                         const std::vector<cv::Point>& line,
                         double l,
                         const GraspSelectionConfig& cfg) {
  const RopePlane plane = rope_plane(rod, rope);
  const std::vector<Placed> pts =
      place_line(frame, rod.T_world_camera, plane, rope, line, cfg.depth_tolerance_m);
  SectionPoint out;
  out.line_px = line;
  if (!pts.empty()) out.end_world = pts.back().p;
  const auto height = [&](const Eigen::Vector3d& p) {
    return (p - rod.center_world).dot(plane.down);
  };
  // first point at or below the lower edge; the stretch above it (hidden by the rod) counts as
  // straight
  std::size_t i0 = 0;
  while (i0 < pts.size() && height(pts[i0].p) < rod.radius_m) ++i0;
  double s = i0 < pts.size() ? std::max(0.0, height(pts[i0].p) - rod.radius_m) : 0.0;
  for (std::size_t i = i0 + 1; i < pts.size(); ++i) {
    const double step = (pts[i].p - pts[i - 1].p).norm();
    if (s + step >= l) {
      const double f = (l - s) / step;
      out.point_world = pts[i - 1].p + f * (pts[i].p - pts[i - 1].p);
      out.point_px =
          cv::Point2f(line[i - 1]) + static_cast<float>(f) * cv::Point2f(line[i] - line[i - 1]);
      out.from_depth = pts[i].from_depth;
      double total = std::max(0.0, height(pts[i0].p) - rod.radius_m);
      for (std::size_t k = i0 + 1; k < pts.size(); ++k) total += (pts[k].p - pts[k - 1].p).norm();
      out.line_length_m = total;
      return out;
    }
    s += step;
  }
  out.line_length_m = s;
  // extend straight along the line's last extrapolate_fit_px pixels (a least-squares direction;
  // the last 8 pixels, where thinning bends the line into the image border, left out)
  const std::size_t n_all = pts.size();
  const std::size_t n = n_all > 16 ? n_all - 8 : n_all;
  const std::size_t k0 =
      n > static_cast<std::size_t>(cfg.extrapolate_fit_px) ? n - cfg.extrapolate_fit_px : 0;
  std::vector<Eigen::Vector3d> fitted;  // not empty: a section's line has min_line_px pixels
  for (std::size_t k = k0; k < n; ++k) fitted.push_back(pts[k].p);
  const detail::PrincipalAxes fit = detail::principal_axes(fitted);
  const Eigen::Vector3d& mean = fit.centroid;
  Eigen::Vector3d dir = fit.axes.col(2);
  if (!dir.allFinite() || n - k0 < 3) dir = plane.down;
  if (dir.dot(pts[n - 1].p - pts[k0].p) < 0) dir = -dir;
  // from the fitted line's point level with the last used pixel
  const Eigen::Vector3d from = mean + dir.dot(pts[n - 1].p - mean) * dir;
  double s_from = s;
  for (std::size_t k = n; k < n_all; ++k) s_from -= (pts[k].p - pts[k - 1].p).norm();
  out.point_world = from + (l - s_from) * dir;
  const Eigen::Vector2d q =
      frame.intrinsics.project(rod.T_world_camera.inverse() * out.point_world);
  out.point_px = cv::Point2f(static_cast<float>(q.x()), static_cast<float>(q.y()));
  out.from_depth = false;
  out.extrapolated = true;
  return out;
}

//! l_gp must lie in (0, 2] m.
Status check_l_gp(double l_gp_m) {
  if (l_gp_m > 0 && l_gp_m <= 2.0) return {};
  return make_error(ErrorCode::kInvalidArgument,
                    "l_gp " + std::to_string(m_to_mm(l_gp_m)) + " mm, expected in (0, 2000]");
}

//! The sections' lines (active blue, fixed green) and the rod's lower edge (red) on `overlay`.
void draw_sections(cv::Mat& overlay, const RodEstimate& rod, const RopeSections& sections) {
  const auto draw = [&](const std::vector<cv::Point>& line, const cv::Vec3b& colour) {
    for (const auto& p : line) overlay.at<cv::Vec3b>(p) = colour;
  };
  draw(sections.active_px, cv::Vec3b(255, 0, 0));
  if (sections.fixed_px) draw(*sections.fixed_px, cv::Vec3b(0, 200, 0));
  cv::line(overlay, rod.outline_px[3], rod.outline_px[2], cv::Scalar(0, 0, 255), 1);
}

}  // namespace

Result<RopeSections> find_rope_sections(const RgbdFrame& frame,
                                        const RodEstimate& rod,
                                        const RopeEstimate& rope,
                                        const GraspSelectionConfig& cfg,
                                        const RopeSegmenter& segmenter,
                                        const DebugWriter* debug) {
  if (auto s = frame.validate(); !s) return s.error();
  // sub-image: rod box widened, down to the image bottom
  float u_lo = 1e9f, u_hi = -1e9f, v_top = 1e9f;
  for (const auto& p : rod.outline_px)
    u_lo = std::min(u_lo, p.x), u_hi = std::max(u_hi, p.x), v_top = std::min(v_top, p.y);
  const cv::Rect image(0, 0, frame.color.cols, frame.color.rows);
  const cv::Rect roi = cv::Rect(cv::Point(cvFloor(u_lo) - cfg.side_margin_px, cvFloor(v_top) - 10),
                                cv::Point(cvCeil(u_hi) + cfg.side_margin_px, frame.color.rows)) &
                       image;
  if (roi.area() == 0)
    return make_error(ErrorCode::kNotVisible, "the rod's box lies outside the image");
  const cv::Mat sub = frame.color(roi);
  auto m1r = segmenter.segment(sub);
  if (!m1r) return m1r.error();
  cv::Mat m1 = m1r.value();
  cv::Mat hsv;
  cv::cvtColor(sub, hsv, cv::COLOR_BGR2HSV);
  HueRange loose = rope.hue;
  loose.lo = std::fmod(loose.lo - cfg.loose_hue_margin + 180.0, 180.0);
  loose.hi = std::fmod(loose.hi + cfg.loose_hue_margin, 180.0);
  cv::Mat m2 = hue_range_mask(hsv, loose, cfg.loose_gate);
  cv::morphologyEx(m2, m2, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  // M2 only bridges gaps along a hanging section: of a loose-hue run much wider than the rope
  // (the table's beige under a red cord) only what lies within a rope diameter of M1 in the same
  // row is kept, or the run would carry the line off the cord
  const int widest =
      std::max(3, static_cast<int>(std::lround(cfg.loose_max_width_diameters * rope.diameter_px)));
  const int near = std::max(1, static_cast<int>(std::lround(rope.diameter_px)));
  std::vector<int> left(static_cast<std::size_t>(m2.cols));  // per column of a wide run
  for (int v = 0; v < m2.rows; ++v) {
    std::uint8_t* row = m2.ptr<std::uint8_t>(v);
    const std::uint8_t* core = m1.ptr<std::uint8_t>(v);
    for (int u = 0; u < m2.cols;) {
      int e = u;
      while (e < m2.cols && row[e]) ++e;
      if (e - u > widest) {
        int last = -(1 << 20);  // distance to the nearest M1 pixel on the left, then on the right
        for (int x = u; x < e; ++x) {
          if (core[x]) last = x;
          left[static_cast<std::size_t>(x)] = x - last;
        }
        last = 1 << 20;
        for (int x = e - 1; x >= u; --x) {
          if (core[x]) last = x;
          if (std::min(left[static_cast<std::size_t>(x)], last - x) > near) row[x] = 0;
        }
      }
      u = std::max(e, u + 1);
    }
  }
  // fusion: a vertical run of M2 that touches M1 joins M1
  cv::Mat fused = m1.clone();
  for (int u = 0; u < m2.cols; ++u) {
    for (int v = 0; v < m2.rows;) {
      if (!m2.at<std::uint8_t>(v, u)) {
        ++v;
        continue;
      }
      int e = v;
      bool touches = false;
      while (e < m2.rows && m2.at<std::uint8_t>(e, u))
        touches |= m1.at<std::uint8_t>(e, u) != 0, ++e;
      if (touches) fused(cv::Range(v, e), cv::Range(u, u + 1)).setTo(255);
      v = e;
    }
  }
  // keep what lies below the rod's lower edge, then thin
  cv::Mat below = fused.clone();
  for (int u = 0; u < below.cols; ++u) {
    const int edge =
        static_cast<int>(std::ceil(lower_edge_v(rod, static_cast<float>(u + roi.x)))) - roi.y + 1;
    if (edge > 0) below(cv::Range(0, std::min(edge, below.rows)), cv::Range(u, u + 1)).setTo(0);
  }
  const cv::Mat skeleton = skeletonize(below);
  std::vector<std::vector<cv::Point>> lines;  // image coordinates, from the rod downward
  for (const auto& piece : skeleton_pieces(skeleton)) {
    if (static_cast<int>(piece.size()) < cfg.min_line_px) continue;
    // start at the piece's pixel nearest the rod's edge, trace to its farthest point
    const auto top =
        std::min_element(piece.begin(), piece.end(), [&](const cv::Point& a, const cv::Point& b) {
          return a.y - lower_edge_v(rod, a.x + roi.x) < b.y - lower_edge_v(rod, b.x + roi.x);
        });
    auto path = farthest_path(skeleton, *top);
    if (static_cast<int>(path.size()) < cfg.min_line_px) continue;
    std::vector<cv::Point> line;
    for (const auto& p : path) line.emplace_back(p.x + roi.x, p.y + roi.y);
    lines.push_back(std::move(line));
  }
  if (lines.empty()) {
    return make_error(ErrorCode::kNotVisible,
                      "no rope line of at least " + std::to_string(cfg.min_line_px) +
                          " px below the rod (segmenter '" + segmenter.name() +
                          "'); expected the rope's hanging sections");
  }
  std::sort(
      lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  if (lines.size() > 2) lines.resize(2);
  RopeSections out;
  std::size_t active = 0;
  if (lines.size() == 2) {
    // the robot's right arm is toward world -y: the line whose top lies farther that way is fixed
    const Pose T_camera_world = rod.T_world_camera.inverse();
    const Eigen::Vector2d a = frame.intrinsics.project(T_camera_world * rod.center_world);
    const Eigen::Vector2d b = frame.intrinsics.project(
        T_camera_world * (rod.center_world - 0.1 * Eigen::Vector3d::UnitY()));
    const Eigen::Vector2d right = (b - a).normalized();
    const auto along = [&](const std::vector<cv::Point>& l) {
      return Eigen::Vector2d(l[0].x, l[0].y).dot(right);
    };
    active = along(lines[0]) > along(lines[1]) ? 1 : 0;
    out.fixed_px = lines[1 - active];
  } else {
    out.fixed_note =
        "one rope line below the rod: the fixed section is not visible (held behind the rod)";
  }
  out.active_px = lines[active];
  if (debug) {
    cv::Mat overlay = frame.color.clone();
    cv::rectangle(overlay, roi, cv::Scalar(255, 255, 255), 1);
    overlay(roi).setTo(cv::Scalar(255, 200, 0), fused);
    draw_sections(overlay, rod, out);
    debug->write("grasp_sections", overlay);
    debug->write("grasp_m1", m1);
    debug->write("grasp_fused", fused);
    debug->write("grasp_skeleton", skeleton);
  }
  return out;
}

Result<SectionPoint> point_on_section(const RgbdFrame& frame,
                                      const RodEstimate& rod,
                                      const RopeEstimate& rope,
                                      const std::vector<cv::Point>& line_px,
                                      double l_gp_m,
                                      const GraspSelectionConfig& cfg) {
  if (Status st = check_l_gp(l_gp_m); !st) return st.error();
  if (line_px.size() < 2) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "a section line of " + std::to_string(line_px.size()) + " px, expected at least 2");
  }
  return point_along(frame, rod, rope, line_px, l_gp_m, cfg);
}

bool section_too_short(const SectionPoint& point,
                       double l_gp_m,
                       int image_rows,
                       const GraspSelectionConfig& cfg) {
  const std::vector<cv::Point>& line = point.line_px;
  if (line.empty() || line.back().y >= image_rows - cfg.image_bottom_margin_px) return false;
  if (point.extrapolated) return true;
  return point.end_world.z() > cfg.table_clearance_m &&
         point.line_length_m - l_gp_m < cfg.min_tail_m;
}

Result<GraspSelection> select_grasp(const RgbdFrame& frame,
                                    const RodEstimate& rod,
                                    const RopeEstimate& rope,
                                    const GraspRequest& request,
                                    const GraspSelectionConfig& cfg,
                                    const RopeSegmenter& segmenter,
                                    const DebugWriter* debug) {
  for (double l : {request.l_gp_active_m, request.l_gp_fixed_m}) {
    if (Status st = check_l_gp(l); !st) return st.error();
  }
  auto sections = find_rope_sections(frame, rod, rope, cfg, segmenter, debug);
  if (!sections) return sections.error();
  GraspSelection out;
  out.l_gp_m = request.l_gp_active_m;
  out.fixed_note = sections->fixed_note;
  if (sections->fixed_px)
    out.fixed = point_along(frame, rod, rope, *sections->fixed_px, request.l_gp_fixed_m, cfg);
  out.active = point_along(frame, rod, rope, sections->active_px, request.l_gp_active_m, cfg);
  if (debug) {
    cv::Mat overlay = frame.color.clone();
    draw_sections(overlay, rod, sections.value());
    cv::circle(overlay, out.active.point_px, 6, cv::Scalar(0, 0, 255), 2);
    if (out.fixed) cv::circle(overlay, out.fixed->point_px, 6, cv::Scalar(0, 0, 255), 2);
    debug->write("grasp_overlay", overlay);
  }
  return out;
}

}  // namespace ropewrap::perception
