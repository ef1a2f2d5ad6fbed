#include "perception/camera_localisation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>

#include "perception/detail/principal_axes.hpp"

namespace ropewrap::perception {
namespace {

struct Plane {
  Eigen::Vector3d normal;  //!< unit, toward the camera
  Eigen::Vector3d point;
};

//! Least-squares plane through `pts` (the smallest principal axis of their scatter), its normal
//! toward the camera at the origin. Precondition: pts.size() >= 3.
Plane fit_plane(const std::vector<Eigen::Vector3d>& pts) {
  const detail::PrincipalAxes pa = detail::principal_axes(pts);
  const Eigen::Vector3d n = pa.axes.col(0);
  return Plane{n.dot(pa.centroid) > 0 ? Eigen::Vector3d(-n) : n, pa.centroid};
}

//! Plane fitted to the depth inside the marker's quiet zone, in the camera frame; empty when
//! fewer than 30 pixels there have depth or fewer than half lie on the plane. Whatever stands in
//! front of part of the zone is left out: the points within one marker size of the median depth are
//! fitted, then twice those within `inlier_m` of the last plane (a heavy yarn riding over the rod
//! poked into the zone's lower edge: 5524 points from 0.575 to 0.947 m, a plane fitted to all of
//! them came out 42° off and put the camera 0.6 m from where it was). Written here: OpenCV's core
//! has no robust plane fit, and the zone's few thousand points need no RANSAC.
std::optional<Plane> depth_plane(const RgbdFrame& frame,
                                 const std::vector<cv::Point2f>& corners,
                                 double marker_size_m) {
  constexpr double inlier_m = 0.01;  // a few sigma of the D415 depth noise at ~1 m
  constexpr std::size_t min_points = 30;
  cv::Point2f centre(0, 0);
  for (const auto& c : corners) centre += 0.25f * c;
  std::vector<cv::Point> quad;
  for (const auto& c : corners) quad.push_back(centre + 1.25f * (c - centre));
  cv::Mat mask = cv::Mat::zeros(frame.depth.size(), CV_8UC1);
  cv::fillConvexPoly(mask, quad, 255);
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      const double z = mask.at<std::uint8_t>(v, u) ? frame.depth_m(u, v) : 0.0;
      if (z > 0) pts.push_back(frame.intrinsics.unproject(u, v, z));
    }
  }
  if (pts.size() < min_points) return std::nullopt;
  std::vector<double> z;
  for (const auto& p : pts) z.push_back(p.z());
  std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
  const double median_z = z[z.size() / 2];
  std::vector<Eigen::Vector3d> kept;
  for (const auto& p : pts) {
    if (std::abs(p.z() - median_z) <= marker_size_m) kept.push_back(p);
  }
  if (kept.size() < min_points) return std::nullopt;
  Plane plane = fit_plane(kept);
  std::size_t near_count = 0;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector3d> near;
    for (const auto& p : pts) {
      if (std::abs(plane.normal.dot(p - plane.point)) <= inlier_m) near.push_back(p);
    }
    near_count = near.size();
    if (near_count < min_points) return std::nullopt;
    plane = fit_plane(near);
  }
  // most of the zone must be the marker's face, or the plane is not the marker's
  if (2 * near_count < pts.size()) return std::nullopt;
  return plane;
}

}  // namespace

Result<CameraLocalisation> localise_camera(const RgbdFrame& frame,
                                           const FiducialMarker& marker,
                                           const Pose& T_world_marker) {
  if (auto s = frame.validate(); !s) return s.error();
  cv::Mat grey;
  cv::cvtColor(frame.color, grey, cv::COLOR_BGR2GRAY);
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dictionary, corners, ids, params);
  int found = -1;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] == marker.id) found = static_cast<int>(i);
  }
  if (found < 0) {
    std::ostringstream seen;
    for (int id : ids) seen << " " << id;
    return make_error(ErrorCode::kNotVisible,
                      "marker " + marker.dictionary + " id " + std::to_string(marker.id) +
                          " not found in the colour image (ids seen:" +
                          (ids.empty() ? std::string(" none") : seen.str()) + ")");
  }
  const double h = 0.5 * marker.size_m;
  const std::vector<cv::Point3f> object{{float(-h), float(h), 0.f},
                                        {float(h), float(h), 0.f},
                                        {float(h), float(-h), 0.f},
                                        {float(-h), float(-h), 0.f}};
  const auto& K = frame.intrinsics;
  const cv::Matx33d camera_matrix(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  // IPPE returns the two poses of the planar ambiguity; a small, nearly fronto-parallel marker
  // makes their reprojection errors almost equal, so the depth of the marker's face decides.
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<double> errors;
  const int n = cv::solvePnPGeneric(object,
                                    corners[found],
                                    camera_matrix,
                                    cv::noArray(),
                                    rvecs,
                                    tvecs,
                                    false,
                                    cv::SOLVEPNP_IPPE_SQUARE,
                                    cv::noArray(),
                                    cv::noArray(),
                                    errors);
  if (n < 1) {
    return make_error(
        ErrorCode::kNotVisible,
        "marker id " + std::to_string(marker.id) + " seen but its pose did not solve");
  }
  const auto face = depth_plane(frame, corners[found], marker.size_m);
  int best = 0;
  double best_score = -1e9;
  for (int i = 0; i < n; ++i) {
    cv::Matx33d R;
    cv::Rodrigues(rvecs[i], R);
    const Eigen::Vector3d z_axis(R(0, 2), R(1, 2), R(2, 2));
    const double score = face ? z_axis.dot(face->normal) : -errors[i];
    if (score > best_score) best_score = score, best = i;
  }
  CameraLocalisation out;
  out.reprojection_error_px = errors[best];
  for (int i = 0; i < 4; ++i) out.marker_corners_px[i] = corners[found][i];
  cv::Matx33d R;
  cv::Rodrigues(rvecs[best], R);
  Pose T_camera_marker = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T_camera_marker.linear()(r, c) = R(r, c);
    T_camera_marker.translation()(r) = tvecs[best].at<double>(r);
  }
  out.source = "marker";
  if (face) {
    // The depth plane fixes the marker's tilt far better than 55 px of perspective can: put
    // the corners where their rays meet the plane and register the square to them.
    Eigen::Matrix3Xd src(3, 4), dst(3, 4);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d ray =
          frame.intrinsics.unproject(corners[found][i].x, corners[found][i].y, 1.0);
      dst.col(i) = ray * (face->normal.dot(face->point) / face->normal.dot(ray));
      src.col(i) = Eigen::Vector3d(object[i].x, object[i].y, 0);
    }
    T_camera_marker = Pose(Eigen::umeyama(src, dst, false));
    out.source = "marker+depth";
  }
  out.T_world_camera = T_world_marker * T_camera_marker.inverse();
  if (!out.T_world_camera.matrix().allFinite()) {
    return make_error(ErrorCode::kInvalidArgument, "marker pose is not finite");
  }
  return out;
}

Result<CameraLocalisation> camera_from_frame(const RgbdFrame& frame) {
  if (!frame.T_world_camera) {
    return make_error(
        ErrorCode::kMissingKey,
        "camera.yaml has no T_world_camera and no marker was used to localise the camera");
  }
  CameraLocalisation out;
  out.T_world_camera = *frame.T_world_camera;
  out.source = "camera.yaml";
  return out;
}

}  // namespace ropewrap::perception
