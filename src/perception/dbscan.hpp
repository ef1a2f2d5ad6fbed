#pragma once
// DBSCAN (Ester et al. 1996) on 3-D points with a nanoflann k-d tree. Written here because no
// Debian-packaged library has it with real min-points semantics (PCL's Euclidean clustering is
// single-linkage; Open3D precomputes every neighbourhood, 4x slower here).

#include <Eigen/Core>
#include <vector>

namespace ropewrap::perception {

//! Cluster label of each point (0, 1, ... in order of discovery), -1 for noise. A point is a
//! core point when at least `min_points` points (itself included) lie within `eps_m`.
std::vector<int> dbscan(const std::vector<Eigen::Vector3f>& points, double eps_m, int min_points);

}  // namespace ropewrap::perception
