#pragma once
// The two 3-D fits of rod estimation (paper §III-A): a half-cylinder template registered to the
// rod points P' by ICP (the paper's step, fixed to use P' rather than the whole cluster), then a
// robust least-squares cylinder fit that refines pose and radius (ICP only recovers a pose).
//
// Point-to-point ICP with a nanoflann k-d tree and Eigen's umeyama; the cylinder fit is Eigen's
// Levenberg-Marquardt on the range residual along each viewing ray (or the geometric one) with
// Huber weights (iteratively reweighted), 5 unknowns: axis offset (2), axis tilt (2), radius.

#include <Eigen/Core>
#include <vector>

#include "core/result.hpp"

namespace ropewrap::perception {

struct Cylinder {
  Eigen::Vector3d point{0, 0, 0};  //!< a point on the axis [m]
  Eigen::Vector3d axis{0, 1, 0};   //!< unit direction
  double radius_m{0};
};

struct CylinderFit {
  Cylinder cylinder;
  double rms_m{0};  //!< RMS residual of the points used
  int points{0};    //!< points used (inliers)
  int iterations{0};
};

//! Registers a half-cylinder surface of `initial.radius_m` and `length_m`, its open side facing
//! away from `p_viewer` (what a camera sees of a rod), to `target` (P', thinned). Only the pose
//! changes. Errors: kInvalidArgument when `target` has fewer than 30 points or ICP diverges.
Result<CylinderFit> icp_half_cylinder(const std::vector<Eigen::Vector3d>& target,
                                      const Cylinder& initial,
                                      double length_m,
                                      const Eigen::Vector3d& p_viewer,
                                      int iterations,
                                      double max_correspondence_m);

//! Robust cylinder fit started at `initial`; uses at most `max_points` points (evenly strided).
//! With `p_viewer` (the camera centre) the residual is the range error along each point's
//! viewing ray, the way a depth camera errs (unbiased under depth quantisation); without it,
//! the geometric distance to the surface. Errors: kInvalidArgument (fewer than 30 points, or
//! the fit leaves [r/4, 4r]).
Result<CylinderFit> fit_cylinder(const std::vector<Eigen::Vector3d>& points,
                                 const Cylinder& initial,
                                 double huber_m,
                                 int max_points,
                                 const Eigen::Vector3d* p_viewer = nullptr);

}  // namespace ropewrap::perception
