#pragma once
// Centroid and principal axes of 3-D points (private to src/perception): the eigenvectors of
// their scatter matrix, Eigen's SelfAdjointEigenSolver. The rod's axis is the widest spread of
// its inliers, the marker's plane normal the narrowest of its quiet zone's depth.

#include <Eigen/Eigenvalues>
#include <vector>

namespace ropewrap::perception::detail {

struct PrincipalAxes {
  Eigen::Vector3d centroid;
  Eigen::Matrix3d axes;  //!< unit columns, from the narrowest spread (0) to the widest (2)
};

//! Precondition: `pts` is not empty.
inline PrincipalAxes principal_axes(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : pts) centroid += p;
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) C += (p - centroid) * (p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  return {centroid, es.eigenvectors()};
}

}  // namespace ropewrap::perception::detail
