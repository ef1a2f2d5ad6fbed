#include "perception/wrap_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "perception/rope_estimation.hpp"

namespace ropewrap::perception {
namespace {

struct Run {
  int start, end;  // [start, end)
  double centre() const { return 0.5 * (start + end - 1); }
  int length() const { return end - start; }
};

//! The centre of the rightmost strand of `run`: a run wider than `merged_px` holds two touching
//! strands (the previous turn and the one before it), and its right strand is `strand_px` wide
//! (a strand's edge pixels blend with the rod, so its run is thinner than d). The pair's centre
//! read a paracord's 50 mm gap 1.9 mm wide.
double right_strand_centre(const Run& run, double strand_px, double merged_px) {
  return run.length() > merged_px ? run.end - 1 - 0.5 * (strand_px - 1) : run.centre();
}

//! The median width of the runs no wider than `max_px` over `rows`: one strand's run, which is
//! thinner than d because its edge pixels blend with the rod; `max_px` when there is none.
double single_strand_px(const std::vector<std::vector<Run>>& rows, double max_px) {
  std::vector<int> widths;
  for (const auto& runs : rows) {
    for (const Run& run : runs) {
      if (run.length() <= max_px) widths.push_back(run.length());
    }
  }
  if (widths.empty()) return max_px;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  return widths[widths.size() / 2];
}

//! Rope runs of one row between columns [u0, u1], right to left.
std::vector<Run> runs_right_to_left(const cv::Mat& mask, int v, int u0, int u1) {
  std::vector<Run> out;
  const auto* row = mask.ptr<std::uint8_t>(v);
  for (int u = u1; u >= u0;) {
    if (!row[u]) {
      --u;
      continue;
    }
    int e = u;
    while (e >= u0 && row[e]) --e;
    out.push_back({e + 1, u + 1});
    u = e;
  }
  return out;
}

//! Where a strand followed up from below the rod ends up (follow_up).
struct FollowedStrand {
  double column{std::numeric_limits<double>::quiet_NaN()};  //!< NaN: the strand ended on the way
  //! the strand met another one below the rod's lower edge: which of the two it continues
  //! above the junction, the image cannot tell
  bool joined_below_rod{false};
};

//! The column where the strand through `run` at row `v0` crosses row `v1` < `v0`, followed up
//! row by row: at each row the run nearest the column predicted from the strand's slope over
//! the last d rows, within d/2 of it; through a run wider than `merged_px` (strands touching)
//! the prediction is kept. Such a run below `v_junction` is a junction of two strands.
FollowedStrand follow_up(const cv::Mat& mask,
                         const Run& run,
                         int v0,
                         int v1,
                         double v_junction,
                         int u0,
                         int u1,
                         double d,
                         double merged_px) {
  FollowedStrand out;
  std::vector<double> track{run.centre()};
  const std::size_t window = static_cast<std::size_t>(std::max(2.0, std::ceil(d)));
  for (int v = v0 - 1; v >= v1; --v) {
    const std::size_t k = std::min(window, track.size() - 1);
    const double slope =
        k > 0 ? (track.back() - track[track.size() - 1 - k]) / static_cast<double>(k) : 0.0;
    const double predicted = track.back() + slope;
    const auto runs = runs_right_to_left(mask, v, u0, u1);
    const Run* best = nullptr;
    for (const Run& r : runs) {
      if (predicted < r.start - 0.5 * d || predicted > r.end - 1 + 0.5 * d) continue;
      if (!best || std::abs(r.centre() - predicted) < std::abs(best->centre() - predicted))
        best = &r;
    }
    if (!best) return out;
    const bool merged = best->length() > merged_px;
    if (merged && v > v_junction) out.joined_below_rod = true;
    track.push_back(merged ? predicted : best->centre());
  }
  out.column = track.back();
  return out;
}

//! The row of the rotated image (`M`) where a strand on the rod's front meridian (the side
//! facing the camera, level with the axis: where the truth measures the front gap) crosses the
//! rod's middle: the camera looks down on the rod, so this lies below the face's middle row.
//! `fallback` for a rod standing upright, which has no level front, or a point that does not
//! project.
double front_row(const RgbdFrame& frame,
                 const RodEstimate& rod,
                 double rope_d_m,
                 const cv::Mat& M,
                 double fallback) {
  const Eigen::Vector3d axis = rod.axis_world.normalized();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ().cross(axis);
  if (!(n.norm() > 1e-6)) return fallback;
  n.normalize();
  if (n.dot(rod.T_world_camera.translation() - rod.center_world) < 0) n = -n;
  const Eigen::Vector3d p = rod.center_world + (rod.radius_m + 0.5 * rope_d_m) * n;
  const Eigen::Vector2d px = frame.intrinsics.project(rod.T_world_camera.inverse() * p);
  std::vector<cv::Point2f> q{cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y()))},
      r;
  cv::transform(q, r, M);
  return std::isfinite(r[0].y) ? r[0].y : fallback;
}

struct Strand {
  std::vector<double> v, u;  // row and run centre
  double slope{0}, intercept{0};
  void fit() {
    const double n = static_cast<double>(v.size());
    double mv = 0, mu = 0;
    for (std::size_t i = 0; i < v.size(); ++i) mv += v[i], mu += u[i];
    mv /= n, mu /= n;
    double svv = 0, suv = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      svv += (v[i] - mv) * (v[i] - mv), suv += (v[i] - mv) * (u[i] - mu);
    slope = svv > 0 ? suv / svv : 0;
    intercept = mu - slope * mv;
  }
};

//! Clears the rope pixels of `held`'s image strip that do not lie in front of the rod's axis
//! plane less r/2, or have no depth, and the specks left of it. The strip: 1.5 rope widths each
//! side of the triangle between the section's top, the grasp, and the point on the rod level
//! with the top straight above the grasp — a grasp along the rod pulls the section's top toward
//! it (by ~10 mm on the paracord held 30 mm along), and the section lies straight between its
//! top, somewhere on that edge, and the grasp. A grasp straight below the top: a line.
void drop_held_section(cv::Mat& rope_mask,
                       const RgbdFrame& frame,
                       const RodEstimate& rod,
                       double d_px,
                       const HeldSection& held) {
  const Pose T_camera_world = rod.T_world_camera.inverse();
  const Eigen::Vector3d axis_world = rod.axis_world.normalized();
  const Eigen::Vector3d pulled_top_world =
      held.top_world + axis_world * axis_world.dot(held.grasp_world - held.top_world);
  const Eigen::Vector3d top = T_camera_world * held.top_world,
                        pulled_top = T_camera_world * pulled_top_world,
                        grasp = T_camera_world * held.grasp_world;
  if (!(top.z() > 0 && pulled_top.z() > 0 && grasp.z() > 0)) return;
  std::vector<cv::Point> corners;
  for (const Eigen::Vector3d& p : {top, pulled_top, grasp}) {
    const Eigen::Vector2d q = frame.intrinsics.project(p);
    corners.emplace_back(cvRound(q.x()), cvRound(q.y()));
  }
  cv::Mat strip = cv::Mat::zeros(rope_mask.size(), CV_8UC1);
  cv::fillConvexPoly(strip, corners, 255);
  cv::polylines(strip, corners, true, 255, std::max(3, static_cast<int>(std::ceil(3 * d_px))));
  const Eigen::Vector3d c = T_camera_world * rod.center_world,
                        axis = T_camera_world.linear() * rod.axis_world;
  const Eigen::Vector3d toward_camera = -(c - c.dot(axis) * axis).normalized();
  std::vector<cv::Point> px;
  cv::findNonZero(strip & rope_mask, px);
  for (const cv::Point& p : px) {
    const bool measured = frame.depth.at<std::uint16_t>(p.y, p.x) != 0;
    const bool in_front =
        measured &&
        (frame.intrinsics.unproject(p.x, p.y, frame.depth_m(p.x, p.y)) - c).dot(toward_camera) >=
            -0.5 * rod.radius_m;
    if (!in_front) rope_mask.at<std::uint8_t>(p.y, p.x) = 0;
  }
  // the section's pixels that the depth's noise put in front are specks, not a strand: an
  // opening by 2 x 2 that leaves the rest in place (erosion and dilation anchored at opposite
  // corners; cv::morphologyEx anchors both at the same one and moves the mask by a pixel)
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {2, 2});
  cv::erode(rope_mask, rope_mask, square, cv::Point(0, 0));
  cv::dilate(rope_mask, rope_mask, square, cv::Point(1, 1));
}

//! The overlay (kept valley piece blue, S_r/S_g rows, rod edge red, valley green) and the
//! rotated rope mask; `kept` may be empty and `q` null when the check stopped before the valley.
void write_debug(const DebugWriter& debug,
                 const RgbdFrame& frame,
                 const RodEstimate& rod,
                 const cv::Mat& M,
                 const cv::Mat& mask,
                 const cv::Mat& face_paint,
                 const cv::Mat& kept,
                 const WrapQuality* q) {
  cv::Mat overlay = frame.color.clone();
  cv::Mat Minv;
  cv::invertAffineTransform(M, Minv);
  if (!kept.empty()) {
    cv::Mat kept_back;
    cv::warpAffine(kept, kept_back, Minv, frame.color.size(), cv::INTER_NEAREST);
    overlay.setTo(cv::Scalar(255, 0, 0), kept_back);
  }
  cv::Mat paint_back, painted;
  cv::warpAffine(face_paint, paint_back, Minv, frame.color.size(), cv::INTER_NEAREST);
  cv::cvtColor(paint_back, painted, cv::COLOR_BGR2GRAY);
  paint_back.copyTo(overlay, painted > 0);
  cv::line(overlay, rod.outline_px[3], rod.outline_px[2], cv::Scalar(0, 0, 255), 1);
  if (q && q->last_wrap_found) cv::circle(overlay, q->valley_px, 4, cv::Scalar(0, 255, 0), 2);
  debug.write("wrap_overlay", overlay);
  debug.write("wrap_rope_mask_rotated", mask);
}

}  // namespace

Result<WrapQuality> check_wrap(const RgbdFrame& frame,
                               const RodEstimate& rod,
                               const RopeEstimate& rope,
                               const WrapQualityConfig& cfg,
                               const DebugWriter* debug,
                               const HeldSection* held) {
  if (auto s = frame.validate(); !s) return s.error();
  const double d = rope.diameter_px;
  if (!(d >= 1)) {
    return make_error(ErrorCode::kInvalidArgument,
                      "rope diameter " + std::to_string(d) + " px, expected >= 1");
  }
  const double scale = rod.front_scale_m_per_px(frame.intrinsics.fx);
  // rotate so the lower outline is horizontal
  const cv::Point2f bl = rod.outline_px[3], br = rod.outline_px[2];
  const double angle = std::atan2(br.y - bl.y, br.x - bl.x) * 180.0 / CV_PI;
  const cv::Point2f centre =
      0.25f * (rod.outline_px[0] + rod.outline_px[1] + rod.outline_px[2] + rod.outline_px[3]);
  const cv::Mat M = cv::getRotationMatrix2D(centre, angle, 1.0);
  cv::Mat hsv, rope_mask, mask;
  cv::cvtColor(frame.color, hsv, cv::COLOR_BGR2HSV);
  rope_mask = hue_range_mask(hsv, rope.hue, ChromaGate{});
  cv::morphologyEx(
      rope_mask, rope_mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {2, 2}));
  cv::warpAffine(rope_mask, mask, M, frame.color.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  // the held section is left out of the height's row scan and of the row where the hanging
  // active section is looked for; the strand checks see it
  cv::Mat valley_mask;
  if (held) {
    cv::Mat valley_rope = rope_mask.clone();
    drop_held_section(valley_rope, frame, rod, d, *held);
    cv::warpAffine(
        valley_rope, valley_mask, M, frame.color.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  } else {
    valley_mask = mask;  // shares its pixels, read only
  }
  std::vector<cv::Point2f> o;
  cv::transform(std::vector<cv::Point2f>(rod.outline_px.begin(), rod.outline_px.end()), o, M);
  const int W = mask.cols, H = mask.rows;
  const int u_left = std::clamp(static_cast<int>(std::ceil(std::max(o[0].x, o[3].x))), 0, W - 1);
  const int u_right = std::clamp(static_cast<int>(std::floor(std::min(o[1].x, o[2].x))), 0, W - 1);
  const double v_top = 0.5 * (o[0].y + o[1].y), v_bottom = 0.5 * (o[2].y + o[3].y);
  const double rod_px = v_bottom - v_top;
  WrapQuality out;

  // --- advance: rows of the rod's face
  const int face_lo = static_cast<int>(std::ceil(v_top + cfg.edge_margin * rod_px));
  const int face_hi = static_cast<int>(std::floor(v_bottom - cfg.edge_margin * rod_px));
  int rope_rows = 0;
  std::vector<std::vector<Run>> face_runs;
  std::vector<int> face_rows;
  for (int v = std::max(0, face_lo); v <= std::min(H - 1, face_hi); ++v) {
    face_runs.push_back(runs_right_to_left(mask, v, u_left, u_right));
    face_rows.push_back(v);
  }
  // the row where a strand crosses the rod's front meridian, where the truth measures the gap
  const double v_front = face_rows.empty()
                             ? 0.0
                             : front_row(frame, rod, d * scale, M, face_rows[face_rows.size() / 2]);
  // the gap rows near it: a wide gap between curving strands differs from row to row (a sprung
  // paracord turn's 34 mm front gap read 31.8 mm as the face's mean)
  const double near_front_px = cfg.gap_window_rope_diameters * d;
  double near_gap_sum_px = 0, gap_sum_px = 0;
  int near_gap_rows = 0;
  const double strand_px = single_strand_px(face_runs, cfg.contact_runs * d);
  // Two strands in contact: wider than one strand by half a rope width (an overlapping pair is
  // narrower than 1.5 d: a paracord turn laid 1.1 mm onto the previous one made a 7 px run,
  // 3 px strands and d = 4.8 px, and read as one strand 2.8 mm from the pair before it).
  const double merged_px = std::min(cfg.contact_runs * d, strand_px + 0.5 * d);
  cv::Mat face_paint =
      debug ? cv::Mat::zeros(mask.size(), CV_8UC3) : cv::Mat();  // S_r blue, S_g red
  for (std::size_t r = 0; r < face_runs.size(); ++r) {
    const auto& runs = face_runs[r];
    const int v = face_rows[r];
    if (runs.empty()) continue;
    ++rope_rows;
    const Run& last = runs[0];
    // Areas in rope widths: a run's edge pixels blend with the rod's colour and fall outside the
    // hue range, so a strand measures ~2 px thin; centre spacing minus d does not.
    out.rope_area_px += d;
    const bool near_front = std::abs(v - v_front) <= near_front_px;
    if (last.length() > merged_px) {  // the last two wraps touch
      ++out.gap_rows;
      near_gap_rows += near_front;
      continue;
    }
    if (runs.size() < 2)
      continue;  // the background reaches the rod's end: no previous wrap in this row
    const double gap =
        std::max(0.0, last.centre() - right_strand_centre(runs[1], strand_px, merged_px) - d);
    if (debug) {
      face_paint(cv::Range(v, v + 1), cv::Range(last.start, last.end)).setTo(cv::Scalar(255, 0, 0));
      if (runs[1].end < last.start) {
        face_paint(cv::Range(v, v + 1), cv::Range(runs[1].end, last.start))
            .setTo(cv::Scalar(0, 0, 255));
      }
    }
    out.gap_area_px += gap;
    gap_sum_px += gap;
    ++out.gap_rows;
    if (near_front) near_gap_sum_px += gap, ++near_gap_rows;
  }
  if (rope_rows == 0) {
    return make_error(ErrorCode::kNotVisible,
                      "no rope pixel on the rod's face (hue range [" + std::to_string(rope.hue.lo) +
                          ", " + std::to_string(rope.hue.hi) +
                          "]); expected the wrapped rope there");
  }
  if (out.gap_rows == 0) {
    if (debug) write_debug(*debug, frame, rod, M, mask, face_paint, cv::Mat(), nullptr);
    std::ostringstream m;
    m << "each of the " << rope_rows
      << " rope rows on the rod's face holds one strand no wider than " << cfg.contact_runs
      << " d: no turn lies beside an earlier one, the wrap laid no turn (the rope slipped off "
      << "or was not wound)";
    return make_error(ErrorCode::kRopeLost, m.str());
  }
  const double total = out.gap_area_px + out.rope_area_px;
  out.q_a = total > 0 ? out.gap_area_px / total : 0.0;
  // gap_rows > 0: checked above
  out.gap_m =
      (near_gap_rows > 0 ? near_gap_sum_px / near_gap_rows : gap_sum_px / out.gap_rows) * scale;

  // --- crossing: link runs row to row into strands, fit lines, look for a meeting on the face
  std::vector<Strand> strands, open;
  std::vector<Run> open_runs;
  for (std::size_t r = 0; r < face_runs.size(); ++r) {
    std::vector<Strand> next;
    std::vector<Run> next_runs;
    for (const Run& run : face_runs[r]) {
      if (run.length() > cfg.contact_runs * d) continue;  // merged strands: ends what it touches
      int match = -1;
      for (std::size_t k = 0; k < open_runs.size(); ++k) {
        if (run.start < open_runs[k].end && open_runs[k].start < run.end)
          match = static_cast<int>(k);
      }
      Strand s = match >= 0 ? open[match] : Strand{};
      if (match >= 0) open_runs[match] = Run{0, 0};  // one continuation per strand
      s.v.push_back(face_rows[r]);
      s.u.push_back(run.centre());
      next.push_back(std::move(s));
      next_runs.push_back(run);
    }
    for (std::size_t k = 0; k < open.size(); ++k) {
      if (open_runs[k].length() > 0) strands.push_back(std::move(open[k]));
    }
    open = std::move(next);
    open_runs = std::move(next_runs);
  }
  for (auto& s : open) strands.push_back(std::move(s));
  const std::size_t min_rows =
      std::max<std::size_t>(4, static_cast<std::size_t>(0.25 * face_runs.size()));
  std::vector<Strand> long_strands;
  for (auto& s : strands) {
    if (s.v.size() >= min_rows) {
      s.fit();
      long_strands.push_back(s);
    }
  }
  for (std::size_t a = 0; a < long_strands.size() && !out.crossed; ++a) {
    for (std::size_t b = a + 1; b < long_strands.size(); ++b) {
      const Strand& A = long_strands[a];
      const Strand& B = long_strands[b];
      const double ds = A.slope - B.slope;
      if (std::abs(ds) < cfg.crossing_min_slope_diff) continue;
      const double v_meet = (B.intercept - A.intercept) / ds;
      if (v_meet < v_top || v_meet > v_bottom) continue;
      std::ostringstream m;
      m.precision(3);
      m << "two strands on the rod's face (slopes " << A.slope << " and " << B.slope
        << " px/px) meet at row " << v_meet << " of the rod (rows " << v_top << "-" << v_bottom
        << ")";
      out.crossed = true;
      out.crossing_note = m.str();
      break;
    }
  }

  // --- crossing, second sign: the hanging active section continues the last wrap, which the
  // advance puts rightmost; rope on the rod's face right of it means the last wrap went back
  // over earlier turns.
  // the columns both scans below the rod search: the rod's face widened by 2 d
  const int margin = static_cast<int>(std::ceil(2 * d));
  const int u_lo = std::max(0, u_left - margin), u_hi = std::min(W - 1, u_right + margin);
  if (!out.crossed && !face_runs.empty()) {
    const int probe = static_cast<int>(std::lround(v_bottom + 4 * d));
    if (probe < H) {
      // not the held section, which a thin rope's 4 d reaches below the rod (the clamp's 13 mm):
      // a paracord turn that went back 29 mm past it, its section hanging left of the clamp's,
      // read the clamp's as the hanging one, -6.6 mm
      const auto hanging = runs_right_to_left(valley_mask, probe, u_lo, u_hi);
      // the front meridian's row, as the truth measures it: the camera looks down on the rod,
      // and on the sessions' slanted turns the face's middle row read a turn that went back
      // 13.6 mm as 11.1
      const std::size_t fi = static_cast<std::size_t>(std::clamp<long>(
          std::lround(v_front) - face_rows[0], 0, static_cast<long>(face_rows.size()) - 1));
      const auto& front = face_runs[fi];
      // A turn that sprang forward leaves the hanging section slanting back under the rod: there
      // it lies left of the face's rightmost strand, but followed up it is that strand (three
      // paracord turns that sprang 13-37 mm read as gone back). Not when it met another strand
      // below the rod: a light-yarn turn that went back 15 mm between earlier ones, the previous
      // turn's end hanging as a loop into the section, read as one that sprang. Below the rod:
      // more than d/2 below its lower edge, where the earlier turns pass under it.
      const double v_junction = v_bottom + 0.5 * d;
      const FollowedStrand followed =
          hanging.empty()
              ? FollowedStrand{}
              : follow_up(
                    mask, hanging[0], probe, face_rows[fi], v_junction, u_lo, u_hi, d, merged_px);
      const bool hanging_is_rightmost =
          !front.empty() && !followed.joined_below_rod &&
          followed.column >= front[0].start - 0.5 * d;  // false for NaN
      // beyond: more than 0.9 d right of the section's column below the rod, which slants away
      // from its own face strand (a light-yarn turn that went back 15.8 mm: its section 3.5 px
      // right of its face strand, the previous turn 11.5 px right of the section, d 12 px)
      const bool beyond = !hanging.empty() && !front.empty() &&
                          front[0].centre() > hanging[0].centre() + 0.9 * d &&
                          !hanging_is_rightmost;
      // Where the section meets another strand below the rod and the front row's rightmost run
      // is touching strands, the section continues the one it hangs under: left of the middle
      // between the run's two rightmost strands, the last turn lies beside the previous one on
      // the fixed section's side (a light-yarn turn laid 1 d back, between two earlier ones,
      // read as a tight one; another that went back 14 mm into a run of three touching strands,
      // on an AVX-512 host). Over the saved sessions' wrap frames the
      // sections of turns laid right beside the previous one hung 0.38-0.91 d right of a pair's
      // centre, those of the two turns that went back 0.60 and 0.68 d left of it.
      // The run's strands: two up to 2 strands + d/2 wide, else as many as fit where strands
      // are wide enough to count (count_strands_min_px; none are counted on thinner ones), one
      // strand wide at each end, evenly pitched between.
      const double run_px = !front.empty() && front[0].length() > merged_px
                                ? static_cast<double>(front[0].length())
                                : 0;
      // Two single strands at most d/2 apart count as such a pair where the section hangs
      // straight down over the 2 d above the row it is looked for in: two light-yarn turns that
      // went back 14-16 mm between two earlier ones on a small-in-frame rod (d 11 px) left 1-px
      // seams between the three at the front row, their sections 0.7-0.8 d left of the
      // rightmost, and read as tight (0.2, 1.7 mm; one "converged"). A tight turn's section
      // slanting back onto the previous turn's end lies there too, but its right edge still
      // moves (0.5 d over those rows, on two generated variants' turns; 0-0.2 d on the two above).
      // the rightmost rope column of row v, as `hanging` holds it for the probe's row
      const auto right_edge = [&](int v) {
        const auto runs = runs_right_to_left(valley_mask, v, u_lo, u_hi);
        return runs.empty() ? std::numeric_limits<double>::quiet_NaN()
                            : static_cast<double>(runs[0].end - 1);
      };
      const double seam_pitch_px =
          run_px == 0 && front.size() >= 2
              ? front[0].centre() - right_strand_centre(front[1], strand_px, merged_px)
              : std::numeric_limits<double>::infinity();
      const bool seams =
          seam_pitch_px <= 1.5 * d && !hanging.empty() &&
          std::abs(hanging[0].end - 1 - right_edge(static_cast<int>(std::lround(probe - 2 * d)))) <=
              0.25 * d;  // false for NaN
      const int touching = seams                               ? 2
                           : run_px == 0                       ? 0
                           : run_px <= 2 * strand_px + 0.5 * d ? 2
                           : strand_px >= cfg.count_strands_min_px
                               ? std::max(3, static_cast<int>(std::lround(run_px / strand_px)))
                               : 0;
      const double pitch_px = seams      ? seam_pitch_px
                              : touching ? (run_px - strand_px) / (touching - 1)
                                         : 0;
      const double rightmost_px = seams      ? front[0].centre()
                                  : touching ? right_strand_centre(front[0], strand_px, merged_px)
                                             : 0;
      // the section hangs straight down from a strand above it: its left edge stays within d/4
      // of the probe row's over the 2 d above (a strand's end that joins it from the right, the
      // previous turn's where the last one went back, moves only its right edge); read only
      // where the rule below needs it
      const auto left_edge_straight = [&] {
        for (int v = static_cast<int>(std::lround(probe - 2 * d)); v < probe; ++v) {
          const auto runs = runs_right_to_left(valley_mask, v, u_lo, u_hi);
          if (runs.empty() || std::abs(runs[0].start - hanging[0].start) > 0.25 * d) return false;
        }
        return true;
      };
      const bool beside_on_fixed_side =
          !hanging.empty() && followed.joined_below_rod && touching > 0 &&
          hanging[0].centre() < rightmost_px - 0.5 * pitch_px && (seams || left_edge_straight());
      if (beyond || beside_on_fixed_side) {
        out.crossed = true;
        out.went_back = true;
        std::ostringstream m;
        m.precision(4);
        if (beyond) {
          m << "rope on the rod's face at column " << front[0].centre()
            << " lies beyond the hanging section at " << hanging[0].centre()
            << ": the last wrap went back over earlier turns";
          // the gap is then the truth's, last turn minus previous turn minus d, with the hanging
          // section standing for the last turn and the face's rightmost run for the previous one
          // (the row rule measured between two earlier turns: +2 mm where the last turn lay 27
          // mm on the fixed section's side). A turn laid exactly over the previous one reads -d.
          // The last turn is placed where it crosses the front row, at the strand there nearest
          // the hanging section if one lies within d of it: the section slants, and its column
          // below the rod read a turn that went back 44 mm as 46. Not the rightmost run, which
          // is the previous turn; of a run of touching strands, its right one (the turn above,
          // beside an earlier one, read the previous turn as the last: -d, -7.2 mm).
          const double hang = hanging[0].centre();
          double last = hang;
          double nearest = d;
          for (std::size_t i = 1; i < front.size(); ++i) {
            const double strand = right_strand_centre(front[i], strand_px, merged_px);
            if (std::abs(strand - hang) <= nearest) {
              nearest = std::abs(strand - hang);
              last = strand;
            }
          }
          out.gap_m = -(front[0].centre() - last + d) * scale;
        } else {
          // the run's strand nearest the section (k strands left of its rightmost)
          const int k = std::clamp(
              static_cast<int>(std::lround((rightmost_px - hanging[0].centre()) / pitch_px)),
              1,
              touching - 1);
          m << "the hanging section at column " << hanging[0].centre() << " continues strand "
            << k + 1 << " from the right of the " << touching
            << (seams ? " strands (seams between them)" : " touching strands") << " at columns "
            << (seams ? front[1].start : front[0].start) << "-" << front[0].end - 1
            << " on the rod's face: the last wrap went back beside the previous one";
          // last turn minus previous turn minus d, the run's rightmost strand being the previous
          // turn (a pair: the run's width less one strand)
          out.gap_m = -(k * pitch_px + d) * scale;
        }
        out.crossing_note = m.str();
      }
    }
  }

  // --- height: the paper's row scan below and just above the lower edge
  const int below_px = static_cast<int>(std::ceil(cfg.below_rod_m / scale));
  const int h_lo = std::max(0, static_cast<int>(std::floor(v_bottom - 2 * d)));
  const int h_hi = std::min(H - 1, static_cast<int>(std::ceil(v_bottom)) + below_px);
  cv::Mat kept = cv::Mat::zeros(mask.size(), CV_8UC1);
  for (int v = h_lo; v <= h_hi; ++v) {
    const auto* row = valley_mask.ptr<std::uint8_t>(v);
    auto* k = kept.ptr<std::uint8_t>(v);
    int u = u_hi;
    while (u >= u_lo && !row[u]) --u;  // background
    int dropped = 0;
    while (u >= u_lo && row[u] && dropped < d) --u, ++dropped;  // the hanging section
    int rest = 0;
    while (u - rest >= u_lo && row[u - rest]) ++rest;
    if (rest <= 0.5 * d) {  // the hanging run ends here: skip its last pixels and the gap
      u -= rest;
      while (u >= u_lo && !row[u]) --u;
    }  // else the last wrap touches the hanging section and continues this run
    const int end = u;
    while (u >= u_lo && row[u]) --u;
    // the paper keeps this run only when shorter than d; where the last wrap passes under the
    // rod it runs sideways and is longer, so the whole run is kept
    for (int x = u + 1; x <= end; ++x) k[x] = 255;
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(kept, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (!contours.empty()) {
    // The largest kept piece, and every other of at least a rope width squared: a loose last
    // turn hangs as a loop whose lower part is a piece of its own (a paracord variant's 44 mm
    // loop read h = 2.1 mm from the largest piece alone, and converged); smaller ones are specks.
    const auto largest =
        std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
          return cv::contourArea(a) < cv::contourArea(b);
        });
    cv::Mat piece = cv::Mat::zeros(kept.size(), CV_8UC1);
    for (std::size_t i = 0; i < contours.size(); ++i) {
      if (contours.begin() + static_cast<std::ptrdiff_t>(i) == largest ||
          cv::contourArea(contours[i]) >= d * d) {
        cv::drawContours(piece, contours, static_cast<int>(i), 255, cv::FILLED);
      }
    }
    // The valley is the lowest point of the last wrap's centreline: the piece's lowest pixel
    // lifted by half a rope width. (The paper took the skeleton's lowest point; Zhang-Suen
    // branches run into the corners of a strand's blunt end, ~d/2 below the centreline.)
    std::vector<cv::Point> px;
    cv::findNonZero(piece, px);
    double lowest = -1e9;
    for (const auto& p : px) {
      if (p.y - v_bottom > lowest) lowest = p.y - v_bottom, out.valley_px = p;
    }
    const double h = lowest + 0.5 - 0.5 * d;  // pixel centre to its lower edge, minus the radius
    out.last_wrap_found = lowest > 0;
    out.height_px = h;
    out.valley_px.y -= static_cast<float>(0.5 * d - 0.5);
  }
  // a turn under the rod has its centreline at least a rope radius below the edge
  out.height_px = std::max(out.height_px, 0.5 * d);
  out.height_m = out.height_px * scale;
  if (out.last_wrap_found) {  // back to the unrotated image
    cv::Mat Minv;
    cv::invertAffineTransform(M, Minv);
    std::vector<cv::Point2f> q{out.valley_px}, r;
    cv::transform(q, r, Minv);
    out.valley_px = r[0];
  }
  if (debug) write_debug(*debug, frame, rod, M, mask, face_paint, kept, &out);
  return out;
}

}  // namespace ropewrap::perception
