#include "perception/rod_estimation.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/units.hpp"
#include "perception/cylinder_fit.hpp"
#include "perception/dbscan.hpp"
#include "perception/detail/principal_axes.hpp"
#include "perception/hue.hpp"
#include "perception/inscribed_rectangle.hpp"
#include "perception/point_cloud.hpp"

namespace ropewrap::perception {
namespace {

std::string mm(double m) {
  std::ostringstream s;
  s.precision(3);
  s << m_to_mm(m) << " mm";
  return s.str();
}

//! Half the width of a mask's thickest part [px]: the largest distance to its outside, after a
//! 5 x 5 closing fills the gate's single-pixel dropouts.
double thickness_px(const cv::Mat& mask) {
  const cv::Rect box = cv::boundingRect(mask);
  if (box.empty()) return 0;
  const cv::Rect r =
      (box + cv::Size(8, 8) - cv::Point(4, 4)) & cv::Rect(0, 0, mask.cols, mask.rows);
  cv::Mat closed, dist;
  cv::morphologyEx(
      mask(r), closed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  cv::distanceTransform(closed, dist, cv::DIST_L2, 3);
  double max = 0;
  cv::minMaxLoc(dist, nullptr, &max);
  return max;
}

//! Rod-class mask: 2-means on (cos h, sin h) of the gated pixels of `region`; the thicker class.
//! The paper keeps the larger one, but a thick rope hanging to the table can fill more pixels
//! than a thin rod (a chenille on a 15.4 mm rod seen from a high camera did), while a rope is
//! always the thinner of the two.
cv::Mat rod_class_mask(const cv::Mat& hsv, const cv::Mat& gated, int& rod_pixels, double& rod_hue) {
  std::vector<cv::Point> px;
  cv::findNonZero(gated, px);
  cv::Mat out = cv::Mat::zeros(gated.size(), CV_8UC1);
  rod_pixels = 0;
  if (px.size() < 20) return out;
  // k-means on at most ~8000 of them, then every pixel to its nearer centre
  const std::size_t stride = std::max<std::size_t>(1, px.size() / 8000);
  const auto unit = [&](const cv::Point& p) {
    const double a = hsv.at<cv::Vec3b>(p)[0] * (2 * CV_PI / kHueBins);
    return cv::Vec2f(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
  };
  cv::Mat samples(static_cast<int>((px.size() + stride - 1) / stride), 2, CV_32F);
  for (std::size_t i = 0; i < px.size(); i += stride)
    samples.at<cv::Vec2f>(static_cast<int>(i / stride)) = unit(px[i]);
  cv::Mat labels, centres;
  cv::theRNG().state = 0x5eed;  // deterministic k-means++ seeding
  cv::kmeans(samples,
             2,
             labels,
             cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-4),
             3,
             cv::KMEANS_PP_CENTERS,
             centres);
  const cv::Vec2f c0 = centres.at<cv::Vec2f>(0), c1 = centres.at<cv::Vec2f>(1);
  std::vector<std::uint8_t> label(px.size());
  int count[2] = {0, 0};
  for (std::size_t i = 0; i < px.size(); ++i) {
    const cv::Vec2f x = unit(px[i]);
    label[i] = cv::norm(x - c1) < cv::norm(x - c0) ? 1 : 0;
    ++count[label[i]];
  }
  cv::Mat classes[2] = {cv::Mat::zeros(gated.size(), CV_8UC1),
                        cv::Mat::zeros(gated.size(), CV_8UC1)};
  for (std::size_t i = 0; i < px.size(); ++i) classes[label[i]].at<std::uint8_t>(px[i]) = 255;
  const double thick0 = thickness_px(classes[0]), thick1 = thickness_px(classes[1]);
  const int rod = thick1 > thick0 || (thick1 == thick0 && count[1] > count[0]) ? 1 : 0;
  out = classes[rod];
  rod_pixels = count[rod];
  double h =
      std::atan2(centres.at<float>(rod, 1), centres.at<float>(rod, 0)) * kHueBins / (2 * CV_PI);
  rod_hue = h < 0 ? h + kHueBins : h;
  return out;
}

cv::Mat largest_component(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area)
      best_area = stats.at<int>(i, cv::CC_STAT_AREA), best = i;
  }
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  if (best > 0) out.setTo(255, labels == best);
  return out;
}

}  // namespace

double RodEstimate::front_scale_m_per_px(double fx) const {
  const Eigen::Vector3d cam = T_world_camera.translation();
  return std::max(1e-3, (center_world - cam).norm() - radius_m) / fx;
}

std::array<cv::Point2f, 4> rod_outline(const RodEstimate& rod,
                                       const CameraIntrinsics& K,
                                       const Pose& T_world_camera) {
  const Eigen::Vector3d u = rod.axis_world.normalized();
  const Eigen::Vector3d o = T_world_camera.translation();
  const Pose T_camera_world = T_world_camera.inverse();
  Eigen::Vector3d w = o - rod.center_world;
  w -= w.dot(u) * u;
  const double D = std::max(w.norm(), rod.radius_m * 1.0001);
  const Eigen::Vector3d wh = w / D, side = u.cross(wh);
  const double c = rod.radius_m / D, s = std::sqrt(1 - c * c);
  std::array<Eigen::Vector3d, 2> generator = {rod.radius_m * (c * wh + s * side),
                                              rod.radius_m * (c * wh - s * side)};
  std::array<cv::Point2f, 4> px;
  std::array<std::array<cv::Point2f, 2>, 2> ends;  // [generator][end]
  for (int g = 0; g < 2; ++g) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector3d p =
          rod.center_world + (e ? 0.5 : -0.5) * rod.length_m * u + generator[g];
      const Eigen::Vector2d q = K.project(T_camera_world * p);
      ends[g][e] = cv::Point2f(static_cast<float>(q.x()), static_cast<float>(q.y()));
    }
  }
  // top generator = smaller mean v; each ordered left to right
  const auto mean_v = [&](int g) { return ends[g][0].y + ends[g][1].y; };
  const int top = mean_v(0) < mean_v(1) ? 0 : 1;
  const auto lr = [](std::array<cv::Point2f, 2> e) {
    if (e[0].x > e[1].x) std::swap(e[0], e[1]);
    return e;
  };
  const auto t = lr(ends[top]), b = lr(ends[1 - top]);
  px = {t[0], t[1], b[1], b[0]};
  return px;
}

Result<RodEstimate> estimate_rod(const RgbdFrame& frame,
                                 const Pose& T_world_camera,
                                 const Eigen::Vector3d& p_world_marker,
                                 const RodEstimationConfig& cfg,
                                 const DebugWriter* debug) {
  if (auto s = frame.validate(); !s) return s.error();
  if (cv::countNonZero(frame.depth) == 0) {
    return make_error(ErrorCode::kInvalidArgument,
                      "depth image has no valid pixel (all zero), expected a depth map");
  }
  const Eigen::Vector3d cam = T_world_camera.translation();
  WorldBox box;
  box.lo = Eigen::Vector3f(static_cast<float>(p_world_marker.x() + cfg.crop_front_of_marker_m),
                           static_cast<float>(cam.y() - cfg.crop_half_width_m),
                           static_cast<float>(cfg.crop_above_table_m));
  box.hi = Eigen::Vector3f(static_cast<float>(cam.x()),
                           static_cast<float>(cam.y() + cfg.crop_half_width_m),
                           static_cast<float>(cam.z() + 0.5));
  // every second pixel suffices for clusters of 4 mm voxels (6 px at 0.6 m)
  const std::vector<Eigen::Vector3f> cloud = world_cloud(frame, T_world_camera, box, 2);
  if (cloud.size() < 100) {
    return make_error(ErrorCode::kNotVisible,
                      "only " + std::to_string(cloud.size()) +
                          " depth points between the robot and the camera above the table; "
                          "expected a rod there (at least 100)");
  }
  // 2. voxel grid + DBSCAN, nearest large cluster
  const auto voxels = voxel_downsample(cloud, cfg.voxel_m);
  const auto labels = dbscan(voxels, cfg.dbscan_eps_m, cfg.dbscan_min_points);
  const int n_clusters = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<int> size(n_clusters, 0);
  std::vector<double> dist(n_clusters, 0);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    if (labels[i] < 0) continue;
    ++size[labels[i]];
    dist[labels[i]] += (voxels[i].cast<double>() - cam).norm();
  }
  std::vector<int> candidates;
  int largest = 0;
  for (int c = 0; c < n_clusters; ++c) {
    largest = std::max(largest, size[c]);
    if (size[c] >= cfg.min_cluster_points) candidates.push_back(c);
  }
  if (candidates.empty()) {
    return make_error(ErrorCode::kNotVisible,
                      "no point cluster of at least " + std::to_string(cfg.min_cluster_points) +
                          " voxels in front of the robot (largest: " + std::to_string(largest) +
                          " of " + std::to_string(voxels.size()) + "); no rod in view");
  }
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
    return dist[a] / size[a] < dist[b] / size[b];
  });
  // The nearest cluster is the rod and its support (paper); a grey gripper or arm link nearer
  // the camera fails the chroma gate and is passed over.
  cv::Mat hsv;
  cv::cvtColor(frame.color, hsv, cv::COLOR_BGR2HSV);
  const int W = frame.depth.cols;
  int chosen = -1, rod_pixels = 0;
  double rod_hue = 0;
  cv::Mat region, rod_class;
  for (int c : candidates) {
    WorldBox b;
    b.lo = Eigen::Vector3f(1e9f, 1e9f, 1e9f);
    b.hi = -b.lo;
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      if (labels[i] != c) continue;
      b.lo = b.lo.cwiseMin(voxels[i]);
      b.hi = b.hi.cwiseMax(voxels[i]);
    }
    const float pad = static_cast<float>(cfg.bbox_pad_m + cfg.voxel_m);
    b.lo.array() -= pad;
    b.hi.array() += pad;
    // 3. pixels in the box, hue 2-means on the chroma-gated ones
    region = box_mask(frame, T_world_camera, b);
    const cv::Mat gated = chroma_mask(hsv, cfg.gate, region);
    rod_class = rod_class_mask(hsv, gated, rod_pixels, rod_hue);
    if (rod_pixels >= 200) {
      chosen = c;
      break;
    }
  }
  if (chosen < 0) {
    return make_error(ErrorCode::kNotVisible,
                      "none of the " + std::to_string(candidates.size()) +
                          " large clusters in front of the robot has 200 coloured pixels "
                          "(saturation >= " +
                          std::to_string(cfg.gate.min_saturation) + "); expected a coloured rod");
  }
  // 4. close across the rope, main direction, inscribed rectangle
  cv::Mat closed = cv::Mat::zeros(rod_class.size(), CV_8UC1);
  {
    const cv::Rect roi =
        (cv::boundingRect(rod_class) + cv::Size(2 * cfg.close_kernel_px, 2 * cfg.close_kernel_px)) -
        cv::Point(cfg.close_kernel_px, cfg.close_kernel_px);
    const cv::Rect r = roi & cv::Rect(0, 0, rod_class.cols, rod_class.rows);
    // a flat kernel bridges the rope where it crosses the rod; rectangles are separable, fast
    cv::morphologyEx(rod_class(r),
                     closed(r),
                     cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, {cfg.close_kernel_px, 5}));
  }
  closed = largest_component(closed);
  const cv::Moments mo = cv::moments(closed, true);
  const double angle = 0.5 * std::atan2(2 * mo.mu11, mo.mu20 - mo.mu02);
  const auto rect = largest_inscribed_rotated_rect(closed, angle);
  std::vector<cv::Point> poly;
  for (const auto& p : rect) poly.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::Mat q_prime = cv::Mat::zeros(frame.depth.size(), CV_8UC1);
  if (cv::contourArea(poly) < 100) {
    return make_error(ErrorCode::kNotVisible,
                      "the rod mask holds no rectangle of 100 px or more; no rod in view");
  }
  cv::fillConvexPoly(q_prime, poly, 255);

  // P' = rod-class pixels inside Q' with depth
  const Pose T = T_world_camera;
  const auto& K = frame.intrinsics;
  std::vector<Eigen::Vector3d> p_prime;
  for (int v = 0; v < q_prime.rows; ++v) {
    for (int u = 0; u < W; ++u) {
      if (!q_prime.at<std::uint8_t>(v, u) || !rod_class.at<std::uint8_t>(v, u)) continue;
      const double z = frame.depth_m(u, v);
      if (z <= 0) continue;
      p_prime.push_back(T * K.unproject(u, v, z));
    }
  }
  if (p_prime.size() < 200) {
    return make_error(ErrorCode::kNotVisible,
                      "the rod rectangle has " + std::to_string(p_prime.size()) +
                          " pixels with depth; expected at least 200");
  }
  // 5. initial cylinder, ICP, robust fit
  const detail::PrincipalAxes spread = detail::principal_axes(p_prime);
  const Eigen::Vector3d centroid = spread.centroid, axis = spread.axes.col(2);
  const double side_px = std::min(cv::norm(rect[1] - rect[2]), cv::norm(rect[0] - rect[3]));
  const double z_c = (T.inverse() * centroid).z();
  Cylinder init;
  init.axis = axis;
  init.radius_m = std::clamp(0.5 * side_px * z_c / K.fx, cfg.min_radius_m, cfg.max_radius_m);
  Eigen::Vector3d away = centroid - cam;
  away = (away - away.dot(axis) * axis).normalized();
  init.point = centroid + 0.6 * init.radius_m * away;
  double extent_lo = 1e9, extent_hi = -1e9;
  for (const auto& p : p_prime) {
    const double s = (p - centroid).dot(axis);
    extent_lo = std::min(extent_lo, s), extent_hi = std::max(extent_hi, s);
  }
  init.point += 0.5 * (extent_lo + extent_hi) * axis;
  std::vector<Eigen::Vector3f> pf(p_prime.size());
  for (std::size_t i = 0; i < p_prime.size(); ++i) pf[i] = p_prime[i].cast<float>();
  std::vector<Eigen::Vector3d> thinned;
  for (const auto& p : voxel_downsample(pf, cfg.icp_voxel_m)) thinned.push_back(p.cast<double>());
  auto icp = icp_half_cylinder(
      thinned, init, extent_hi - extent_lo, cam, cfg.icp_iterations, cfg.icp_max_correspondence_m);
  if (!icp)
    return make_error(ErrorCode::kNotVisible,
                      "the rod rectangle's points are not a cylinder: " + icp.error().message);
  auto fit = fit_cylinder(p_prime, icp->cylinder, cfg.fit_huber_m, cfg.fit_max_points, &cam);
  if (!fit)
    return make_error(ErrorCode::kNotVisible,
                      "the rod rectangle's points are not a cylinder: " + fit.error().message);
  const Cylinder& cyl = fit->cylinder;
  if (cyl.radius_m < cfg.min_radius_m || cyl.radius_m > cfg.max_radius_m) {
    return make_error(ErrorCode::kNotVisible,
                      "fitted rod radius " + mm(cyl.radius_m) + " outside [" +
                          mm(cfg.min_radius_m) + ", " + mm(cfg.max_radius_m) + "]");
  }
  // 6. ends from the rod-class points on the fitted surface
  Eigen::Vector3d u = cyl.axis.normalized();
  if (u.y() < 0 || (std::abs(u.y()) < 1e-6 && u.x() < 0)) u = -u;
  std::vector<double> s_along;
  const double tol = std::max(3 * fit->rms_m, 0.002);
  for (int v = 0; v < rod_class.rows; ++v) {
    for (int x = 0; x < W; ++x) {
      if (!rod_class.at<std::uint8_t>(v, x)) continue;
      const double z = frame.depth_m(x, v);
      if (z <= 0) continue;
      const Eigen::Vector3d d = T * K.unproject(x, v, z) - cyl.point;
      const double s = d.dot(u);
      if (std::abs((d - s * u).norm() - cyl.radius_m) < tol) s_along.push_back(s);
    }
  }
  std::sort(s_along.begin(), s_along.end());
  const std::size_t n = s_along.size();
  const std::size_t k = static_cast<std::size_t>(cfg.length_trim_fraction * n);
  const double s_lo = s_along[k], s_hi = s_along[n - 1 - k];
  RodEstimate out;
  out.axis_world = u;
  out.radius_m = cyl.radius_m;
  out.length_m = s_hi - s_lo;
  out.center_world = cyl.point + 0.5 * (s_lo + s_hi) * u;
  out.fit_rms_m = fit->rms_m;
  out.fit_points = fit->points;
  out.icp_rms_m = icp->rms_m;
  out.box_px = rect;
  out.T_world_camera = T_world_camera;
  out.cluster_points = size[chosen];
  out.hue = rod_hue;
  if (out.length_m < cfg.min_length_m) {
    return make_error(
        ErrorCode::kNotVisible,
        "rod length " + mm(out.length_m) + " below the minimum " + mm(cfg.min_length_m));
  }
  out.outline_px = rod_outline(out, K, T_world_camera);
  // The fitted cylinder must look as wide as the coloured mask it came from: a thin coloured
  // thing (a rope, when the rod is grey) fits a cylinder far wider than its own image. The
  // mask's width is the third widest of nine cross-sections along the rectangle: parts may be
  // occluded (narrower), and a same-coloured strand hanging from the rod makes one or two of
  // them run down the strand (wider).
  const cv::Point2f along = 0.5f * (rect[1] + rect[2]) - 0.5f * (rect[0] + rect[3]);
  const cv::Point2f across = rect[3] - rect[0];
  const cv::Point2f normal = across * (1.0f / std::max(1.0f, static_cast<float>(cv::norm(across))));
  std::vector<double> runs;
  for (int k = 1; k < 10; ++k) {
    const cv::Point2f mid = 0.5f * (rect[0] + rect[3]) + (k / 10.0f) * along;
    int run = 0;
    for (int dir : {-1, 1}) {
      for (int t = dir > 0 ? 0 : 1;; ++t) {
        const cv::Point p(cvRound(mid.x + dir * t * normal.x), cvRound(mid.y + dir * t * normal.y));
        if (p.x < 0 || p.y < 0 || p.x >= closed.cols || p.y >= closed.rows ||
            !closed.at<std::uint8_t>(p))
          break;
        ++run;
      }
    }
    runs.push_back(run);
  }
  std::sort(runs.begin(), runs.end());
  const double mask_px = runs[runs.size() - 3];
  const double outline_px = 0.5 * (cv::norm(out.outline_px[0] - out.outline_px[3]) +
                                   cv::norm(out.outline_px[1] - out.outline_px[2]));
  if (mask_px < 0.6 * outline_px || mask_px > 1.3 * outline_px) {
    std::ostringstream m;
    m.precision(3);
    m << "the rod mask is " << mask_px << " px wide but the fitted cylinder (r "
      << m_to_mm(out.radius_m) << " mm) would look " << outline_px
      << " px wide; expected 0.6-1.3 times: no rod in view";
    return make_error(ErrorCode::kNotVisible, m.str());
  }
  if (debug) {
    cv::Mat overlay = frame.color.clone();
    overlay.setTo(cv::Scalar(0, 255, 255), region & ~rod_class);
    cv::polylines(overlay, poly, true, cv::Scalar(0, 0, 255), 2);
    std::vector<cv::Point> outline;
    for (const auto& p : out.outline_px) outline.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::polylines(overlay, outline, true, cv::Scalar(0, 255, 0), 1);
    debug->write("rod_overlay", overlay);
    debug->write("rod_cluster_mask", region);
    debug->write("rod_class_mask", rod_class);
  }
  return out;
}

}  // namespace ropewrap::perception
