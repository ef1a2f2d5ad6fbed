#include "perception/point_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ropewrap::perception {

std::vector<Eigen::Vector3f> world_cloud(const RgbdFrame& frame,
                                         const Pose& T_world_camera,
                                         const WorldBox& box,
                                         int stride) {
  std::vector<Eigen::Vector3f> out;
  const auto& K = frame.intrinsics;
  const Eigen::Matrix3f R = T_world_camera.linear().cast<float>();
  const Eigen::Vector3f t = T_world_camera.translation().cast<float>();
  const float scale = static_cast<float>(frame.depth_scale_m);
  const float ifx = static_cast<float>(1.0 / K.fx), ify = static_cast<float>(1.0 / K.fy);
  const float cx = static_cast<float>(K.cx), cy = static_cast<float>(K.cy);
  out.reserve(frame.depth.total() / (2 * stride * stride));
  for (int v = 0; v < frame.depth.rows; v += stride) {
    const auto* row = frame.depth.ptr<std::uint16_t>(v);
    for (int u = 0; u < frame.depth.cols; u += stride) {
      if (row[u] == 0) continue;
      const float z = row[u] * scale;
      const Eigen::Vector3f p = R * Eigen::Vector3f((u - cx) * ifx * z, (v - cy) * ify * z, z) + t;
      if (!box.contains(p)) continue;
      out.push_back(p);
    }
  }
  return out;
}

cv::Mat box_mask(const RgbdFrame& frame, const Pose& T_world_camera, const WorldBox& box) {
  cv::Mat mask = cv::Mat::zeros(frame.depth.size(), CV_8UC1);
  // image rectangle of the box's corners (the whole image if a corner is behind the camera)
  const Pose T_camera_world = T_world_camera.inverse();
  cv::Rect roi(0, 0, frame.depth.cols, frame.depth.rows);
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  bool in_front = true;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1 ? box.hi : box.lo).x(),
                            (c & 2 ? box.hi : box.lo).y(),
                            (c & 4 ? box.hi : box.lo).z());
    const Eigen::Vector3d q = T_camera_world * p;
    if (q.z() <= 1e-3) in_front = false;
    if (!in_front) break;
    const Eigen::Vector2d px = frame.intrinsics.project(q);
    u0 = std::min(u0, px.x()), u1 = std::max(u1, px.x()), v0 = std::min(v0, px.y()),
    v1 = std::max(v1, px.y());
  }
  if (in_front) {
    roi &= cv::Rect(
        cv::Point(static_cast<int>(std::floor(u0)) - 1, static_cast<int>(std::floor(v0)) - 1),
        cv::Point(static_cast<int>(std::ceil(u1)) + 2, static_cast<int>(std::ceil(v1)) + 2));
  }
  const auto& K = frame.intrinsics;
  const Eigen::Matrix3f R = T_world_camera.linear().cast<float>();
  const Eigen::Vector3f t = T_world_camera.translation().cast<float>();
  const float scale = static_cast<float>(frame.depth_scale_m);
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    const auto* row = frame.depth.ptr<std::uint16_t>(v);
    auto* m = mask.ptr<std::uint8_t>(v);
    for (int u = roi.x; u < roi.x + roi.width; ++u) {
      if (row[u] == 0) continue;
      const float z = row[u] * scale;
      const Eigen::Vector3f p = R * Eigen::Vector3f(static_cast<float>((u - K.cx) / K.fx) * z,
                                                    static_cast<float>((v - K.cy) / K.fy) * z,
                                                    z) +
                                t;
      if (box.contains(p)) m[u] = 255;
    }
  }
  return mask;
}

std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points,
                                              double leaf_m) {
  // key = 21 bits per axis around an origin at the minimum corner
  Eigen::Vector3f lo(1e9f, 1e9f, 1e9f);
  for (const auto& p : points) lo = lo.cwiseMin(p);
  const float inv = static_cast<float>(1.0 / leaf_m);
  std::vector<std::pair<std::uint64_t, int>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f c = ((points[i] - lo) * inv).array().floor();
    const auto k = [](float f) { return static_cast<std::uint64_t>(std::min(f, 2097151.f)); };
    keyed[i] = {(k(c.x()) << 42) | (k(c.y()) << 21) | k(c.z()), static_cast<int>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<Eigen::Vector3f> out;
  for (std::size_t i = 0; i < keyed.size();) {
    std::size_t j = i;
    Eigen::Vector3f sum(0, 0, 0);
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j)
      sum += points[keyed[j].second];
    out.push_back(sum / static_cast<float>(j - i));
    i = j;
  }
  return out;
}

}  // namespace ropewrap::perception
