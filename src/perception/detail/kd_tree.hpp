#pragma once
// nanoflann over a std::vector of Eigen 3-vectors (private to src/perception). One adaptor for
// the float clouds of DBSCAN and the double points of ICP; nanoflann 1.4's API (squared
// distances, std::pair results) is wrapped here only (notes/perception-findings.md §8).

#include <nanoflann.hpp>
#include <vector>

namespace ropewrap::perception::detail {

template <class Vector>
struct PointsAdaptor {
  using Scalar = typename Vector::Scalar;
  const std::vector<Vector>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  Scalar kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};

template <class Vector>
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<typename Vector::Scalar, PointsAdaptor<Vector>>,
    PointsAdaptor<Vector>,
    3>;

}  // namespace ropewrap::perception::detail
