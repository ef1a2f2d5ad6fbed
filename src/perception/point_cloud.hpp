#pragma once
// The frame's depth as a world-frame point cloud that remembers its pixels (the paper's
// (p, q) pairs of §III-A), and the two reductions rod estimation runs on it.
//
// Crop and voxel grid are written here (a few lines each, 3-5x faster than PCL or Open3D on
// this data, notes/perception-findings.md §3); Eigen types, no templates in the interface.

#include <vector>

#include <Eigen/Core>

#include "core/rgbd_frame.hpp"

namespace ropewrap::perception {

struct WorldCloud {
  std::vector<Eigen::Vector3f> points;  //!< world frame [m]
  std::vector<int> pixels;              //!< v * width + u of each point
};

//! Axis-aligned box in the world frame.
struct WorldBox {
  Eigen::Vector3f lo{-1e9f, -1e9f, -1e9f};
  Eigen::Vector3f hi{1e9f, 1e9f, 1e9f};
  bool contains(const Eigen::Vector3f& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

//! Every `stride`-th valid depth pixel (in u and v) inside `box`, back-projected and moved to
//! the world frame.
WorldCloud world_cloud(const RgbdFrame& frame, const Pose& T_world_camera, const WorldBox& box = {}, int stride = 1);

//! CV_8UC1 mask of the pixels whose depth point lies inside `box` (every pixel, searched only
//! within the image rectangle the box projects to).
cv::Mat box_mask(const RgbdFrame& frame, const Pose& T_world_camera, const WorldBox& box);

//! Voxel grid: the centroid of the points in each occupied cube of edge `leaf_m`, in a
//! deterministic order (sorted by voxel key).
std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points, double leaf_m);

}  // namespace ropewrap::perception
