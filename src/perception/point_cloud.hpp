#pragma once
// The frame's depth as a world-frame point cloud, the pixel mask of a 3-D box (the paper's
// P -> Q correspondence of §III-A) and the voxel grid rod estimation runs on.
//
// Crop and voxel grid are written here (a few lines each, 3-5x faster than PCL or Open3D on
// this data, notes/perception-findings.md §3); Eigen types, no templates in the interface.

#include <Eigen/Core>
#include <vector>

#include "core/rgbd_frame.hpp"

namespace ropewrap::perception {

//! Axis-aligned box in the world frame.
struct WorldBox {
  Eigen::Vector3f lo{-1e9f, -1e9f, -1e9f};
  Eigen::Vector3f hi{1e9f, 1e9f, 1e9f};
  bool contains(const Eigen::Vector3f& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

//! Every `stride`-th valid depth pixel (in u and v) inside `box`, back-projected and moved to
//! the world frame [m].
std::vector<Eigen::Vector3f> world_cloud(const RgbdFrame& frame,
                                         const Pose& T_world_camera,
                                         const WorldBox& box = {},
                                         int stride = 1);

//! CV_8UC1 mask of the pixels whose depth point lies inside `box` (every pixel, searched only
//! within the image rectangle the box projects to).
cv::Mat box_mask(const RgbdFrame& frame, const Pose& T_world_camera, const WorldBox& box);

//! Voxel grid: the centroid of the points in each occupied cube of edge `leaf_m`, in a
//! deterministic order (sorted by voxel key).
std::vector<Eigen::Vector3f> voxel_downsample(const std::vector<Eigen::Vector3f>& points,
                                              double leaf_m);

}  // namespace ropewrap::perception
