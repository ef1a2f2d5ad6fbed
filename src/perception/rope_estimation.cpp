#include "perception/rope_estimation.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "perception/hue.hpp"

namespace ropewrap::perception {

cv::Mat hue_range_mask(const cv::Mat& hsv,
                       const HueRange& range,
                       const ChromaGate& gate,
                       const cv::Mat& roi) {
  cv::Mat mask = cv::Mat::zeros(hsv.size(), CV_8UC1);
  for (int v = 0; v < hsv.rows; ++v) {
    const auto* px = hsv.ptr<cv::Vec3b>(v);
    const auto* r = roi.empty() ? nullptr : roi.ptr<std::uint8_t>(v);
    auto* m = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < hsv.cols; ++u) {
      if (r && !r[u]) continue;
      if (px[u][1] < gate.min_saturation || px[u][2] < gate.min_value) continue;
      if (range.contains(px[u][0])) m[u] = 255;
    }
  }
  return mask;
}

namespace {

struct StrandWidth {
  double width_px{0};  //!< median run length across the strand, corrected for its slant
  double depth_m{0};   //!< median depth of its pixels (0: none valid)
  int rows{0};         //!< rows with exactly one rope run
};

//! Width of the rope hanging below the rod: 60 rows from 10 px under the rod's lower outline
//! (under the held section's end, cfg.width_below_held_section_m), within the rod's columns,
//! where the hue mask has exactly one run.
StrandWidth hanging_strand_width(const cv::Mat& hsv,
                                 const RgbdFrame& frame,
                                 const RodEstimate& rod,
                                 const HueRange& hue,
                                 const RopeEstimationConfig& cfg) {
  StrandWidth out;
  const auto& o = rod.outline_px;
  const float left = std::max(0.f, std::min(o[0].x, o[3].x)),
              right = std::min(float(hsv.cols - 1), std::max(o[1].x, o[2].x));
  const float bottom = std::max(o[2].y, o[3].y);
  const double held_px =
      cfg.width_below_held_section_m / rod.front_scale_m_per_px(frame.intrinsics.fx);
  const int v0 = static_cast<int>(bottom) + static_cast<int>(std::ceil(held_px)) + 10;
  const int v1 = std::min(hsv.rows, v0 + 60);
  std::vector<double> runs, centres, rows, depths;
  for (int v = std::max(0, v0); v < v1; ++v) {
    int n_runs = 0, start = -1, len = 0;
    const auto* px = hsv.ptr<cv::Vec3b>(v);
    for (int u = static_cast<int>(left); u <= static_cast<int>(right) + 1; ++u) {
      const bool on = u <= right && px[u][1] >= cfg.gate.min_saturation &&
                      px[u][2] >= cfg.gate.min_value && hue.contains(px[u][0]);
      if (on && start < 0) start = u;
      if (!on && start >= 0) {
        ++n_runs;
        len = u - start;
        if (n_runs == 1) {
          centres.push_back(start + 0.5 * (len - 1));
          for (int k = start; k < u; ++k) {
            if (frame.depth.at<std::uint16_t>(v, k)) depths.push_back(frame.depth_m(k, v));
          }
        }
        start = -1;
      }
    }
    if (n_runs == 1) {
      runs.push_back(len);
      rows.push_back(v);
    } else if (n_runs > 1) {
      centres.pop_back();
    }
  }
  out.rows = static_cast<int>(runs.size());
  if (out.rows < 2) return out;
  // slant of the strand from a least-squares line through the run centres
  double mv = 0, mu = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) mv += rows[i], mu += centres[i];
  mv /= rows.size(), mu /= rows.size();
  double svv = 0, suv = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    svv += (rows[i] - mv) * (rows[i] - mv), suv += (rows[i] - mv) * (centres[i] - mu);
  const double slope = svv > 0 ? suv / svv : 0.0;
  std::nth_element(runs.begin(), runs.begin() + runs.size() / 2, runs.end());
  out.width_px = runs[runs.size() / 2] / std::sqrt(1 + slope * slope);
  if (depths.size() >= 5) {
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
    out.depth_m = depths[depths.size() / 2];
  }
  return out;
}

}  // namespace

Result<RopeEstimate> estimate_rope(const RgbdFrame& frame,
                                   const RodEstimate& rod,
                                   const RopeEstimationConfig& cfg,
                                   const DebugWriter* debug) {
  if (auto s = frame.validate(); !s) return s.error();
  cv::Mat q_prime = cv::Mat::zeros(frame.color.size(), CV_8UC1);
  std::vector<cv::Point> poly;
  for (const auto& p : rod.box_px) poly.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::fillConvexPoly(q_prime, poly, 255);
  cv::Mat hsv;
  cv::cvtColor(frame.color, hsv, cv::COLOR_BGR2HSV);
  const cv::Mat gated = chroma_mask(hsv, cfg.gate, q_prime);
  const HueHistogram hist = hue_histogram(hsv, gated);
  const int offset = rotation_offset(hist);
  const HueHistogram rh = rotate(hist, offset);
  const int t = otsu_threshold(rh);
  const int rod_bin = static_cast<int>(std::lround(rod.hue + offset)) % kHueBins;
  const bool rod_low = rod_bin < t;
  const int lo = rod_low ? t : 0, hi = rod_low ? kHueBins : t;
  double rope_count = 0, rod_sum = 0, rod_count = 0;
  for (int h = 0; h < kHueBins; ++h) {
    if (h >= lo && h < hi) {
      rope_count += rh[h];
    } else {
      rod_count += rh[h], rod_sum += h * rh[h];
    }
  }
  if (rope_count < cfg.min_rope_pixels) {
    return make_error(ErrorCode::kNotVisible,
                      "no rope on the rod: " + std::to_string(static_cast<int>(rope_count)) +
                          " pixels of a second colour in the rod rectangle, expected at least " +
                          std::to_string(cfg.min_rope_pixels));
  }
  const Gaussian g = fit_gaussian(rh, lo, hi);
  RopeEstimate out;
  const auto unrotate = [&](double h) {
    return std::fmod(h - offset + 2.0 * kHueBins, static_cast<double>(kHueBins));
  };
  out.hue_mean = unrotate(g.mu);
  out.hue_sigma = std::max(cfg.min_sigma_hue, g.sigma);
  out.rod_hue_mean = unrotate(rod_sum / std::max(1.0, rod_count));
  out.otsu_threshold = unrotate(t);
  out.rope_pixels = static_cast<int>(rope_count);
  out.hue.lo = unrotate(g.mu - cfg.sigma_range * out.hue_sigma - cfg.frame_hue_drift);
  out.hue.hi = unrotate(g.mu + cfg.sigma_range * out.hue_sigma + cfg.frame_hue_drift);
  const double separation = hue_distance(out.hue_mean, rod.hue);
  if (separation < cfg.min_hue_separation) {
    // Otsu split the rod's own peak: one colour in Q' (no rope, or a rope of the rod's colour)
    std::ostringstream m;
    m.precision(3);
    m << "no rope on the rod: the rod rectangle shows one hue peak (" << rod.hue
      << ", OpenCV units); expected "
      << "a second one at least " << cfg.min_hue_separation
      << " away (a rope of another colour than the rod)";
    return make_error(ErrorCode::kNotVisible, m.str());
  }
  if (out.hue.contains(rod.hue) || out.hue.width() > 90) {
    std::ostringstream m;
    m.precision(3);
    m << "rope and rod colours cannot be told apart: rope hue " << out.hue_mean << " +- "
      << out.hue_sigma << " overlaps the rod hue " << rod.hue << " (OpenCV units)";
    return make_error(ErrorCode::kAmbiguous, m.str());
  }
  // diameter, the paper's way: the largest rope piece inside Q'
  const cv::Mat rope = hue_range_mask(hsv, out.hue, cfg.gate, q_prime);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(rope, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) {
    return make_error(ErrorCode::kNotVisible,
                      "the rope's hue range selects no connected piece on the rod");
  }
  const auto largest =
      std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
        return cv::contourArea(a) < cv::contourArea(b);
      });
  out.min_area_rect = cv::minAreaRect(*largest);
  // the contour runs through the outermost pixel centres: the strip is one pixel wider
  out.diameter_px_on_rod =
      std::min(out.min_area_rect.size.width, out.min_area_rect.size.height) + 1.0;
  // Strands lying side by side on the rod (a pre-wrap) merge into one piece twice as wide, so
  // where the hanging section shows below the rod, its width is the diameter.
  const auto hanging = hanging_strand_width(hsv, frame, rod, out.hue, cfg);
  double depth = rod.front_scale_m_per_px(frame.intrinsics.fx) * frame.intrinsics.fx;
  if (hanging.rows >= 10) {
    out.diameter_px = hanging.width_px;
    out.diameter_source = "hanging section";
    if (hanging.depth_m > 0) depth = hanging.depth_m;
  } else {
    out.diameter_px = out.diameter_px_on_rod;
    out.diameter_source = "rod rectangle";
    cv::Mat piece = cv::Mat::zeros(rope.size(), CV_8UC1);
    cv::drawContours(
        piece, contours, static_cast<int>(largest - contours.begin()), 255, cv::FILLED);
    std::vector<double> z;
    for (int v = 0; v < piece.rows; ++v) {
      for (int u = 0; u < piece.cols; ++u) {
        if (piece.at<std::uint8_t>(v, u) && frame.depth.at<std::uint16_t>(v, u))
          z.push_back(frame.depth_m(u, v));
      }
    }
    if (z.size() >= 5) {
      std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
      depth = z[z.size() / 2];
    }
  }
  out.diameter_m = out.diameter_px * depth / frame.intrinsics.fx;
  if (debug) {
    cv::Mat overlay = frame.color.clone();
    overlay.setTo(cv::Scalar(255, 255, 0), rope);
    cv::polylines(overlay, poly, true, cv::Scalar(0, 0, 255), 1);
    cv::Point2f c[4];
    out.min_area_rect.points(c);
    for (int i = 0; i < 4; ++i) cv::line(overlay, c[i], c[(i + 1) % 4], cv::Scalar(0, 255, 0), 1);
    debug->write("rope_overlay", overlay);
    debug->write("rope_mask", rope);
  }
  return out;
}

}  // namespace ropewrap::perception
