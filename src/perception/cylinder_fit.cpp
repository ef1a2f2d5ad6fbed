#include "perception/cylinder_fit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "core/units.hpp"
#include "perception/detail/kd_tree.hpp"
#include "perception/detail/least_squares.hpp"

namespace ropewrap::perception {
namespace {

using PointsAdaptor = detail::PointsAdaptor<Eigen::Vector3d>;
using Tree = detail::KdTree<Eigen::Vector3d>;

//! Two unit vectors completing `u` to a right-handed orthonormal basis.
void basis(const Eigen::Vector3d& u, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  e1 = (std::abs(u.z()) < 0.9 ? u.cross(Eigen::Vector3d::UnitZ())
                              : u.cross(Eigen::Vector3d::UnitX()))
           .normalized();
  e2 = u.cross(e1);
}

double radial_distance(const Eigen::Vector3d& p,
                       const Eigen::Vector3d& c,
                       const Eigen::Vector3d& u) {
  const Eigen::Vector3d d = p - c;
  return (d - d.dot(u) * u).norm();
}

//! Depth sensors err along the viewing ray: measured range minus the range at which the ray
//! from `o` through `p` first meets the cylinder; where the ray misses, the ray's distance from
//! the surface.
double range_residual(const Eigen::Vector3d& p, const Cylinder& c, const Eigen::Vector3d& o) {
  const Eigen::Vector3d& u = c.axis;
  const double t_meas = (p - o).norm();
  const Eigen::Vector3d d = (p - o) / t_meas;
  const Eigen::Vector3d w = o - c.point;
  const Eigen::Vector3d wp = w - w.dot(u) * u, dp = d - d.dot(u) * u;
  const double a = dp.squaredNorm(), b = 2 * wp.dot(dp),
               cc = wp.squaredNorm() - c.radius_m * c.radius_m;
  const double disc = b * b - 4 * a * cc;
  if (disc < 0 || a < 1e-12) {
    // closest approach of the ray to the axis, minus r (> 0 here)
    const double t = -b / (2 * std::max(a, 1e-12));
    return radial_distance(o + t * d, c.point, u) - c.radius_m;
  }
  return t_meas - (-b - std::sqrt(disc)) / (2 * a);
}

// LM functor: x = (t1, t2, a, b, r) around the start cylinder's frame.
struct CylinderResidual : detail::DynamicResidual {
  const std::vector<Eigen::Vector3d>* pts;
  const std::vector<double>* sqrt_w;
  Eigen::Vector3d c0, u0, e1, e2;
  const Eigen::Vector3d* viewer{nullptr};

  int inputs() const { return 5; }
  int values() const { return static_cast<int>(pts->size()); }

  Cylinder cylinder(const Eigen::VectorXd& x) const {
    Cylinder c;
    c.point = c0 + x[0] * e1 + x[1] * e2;
    c.axis = (u0 + x[2] * e1 + x[3] * e2).normalized();
    c.radius_m = x[4];
    return c;
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const Cylinder c = cylinder(x);
    for (std::size_t i = 0; i < pts->size(); ++i) {
      f[static_cast<int>(i)] = (*sqrt_w)[i] * residual((*pts)[i], c);
    }
    return 0;
  }
  double residual(const Eigen::Vector3d& p, const Cylinder& c) const {
    return viewer ? range_residual(p, c, *viewer)
                  : radial_distance(p, c.point, c.axis) - c.radius_m;
  }
};

}  // namespace

Result<CylinderFit> icp_half_cylinder(const std::vector<Eigen::Vector3d>& target,
                                      const Cylinder& initial,
                                      double length_m,
                                      const Eigen::Vector3d& p_viewer,
                                      int iterations,
                                      double max_correspondence_m) {
  if (target.size() < 30) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "ICP target has " + std::to_string(target.size()) + " points, expected at least 30");
  }
  // template in the initial cylinder's frame, the half facing the viewer
  const Eigen::Vector3d u = initial.axis.normalized();
  Eigen::Vector3d toward = p_viewer - initial.point;
  toward = (toward - toward.dot(u) * u).normalized();
  const Eigen::Vector3d side = u.cross(toward);
  const int n_angle = 36;
  const int n_axial = std::max(10, static_cast<int>(length_m / 0.004));
  Eigen::Matrix3Xd tmpl(3, n_angle * n_axial);
  for (int i = 0; i < n_axial; ++i) {
    const double s = (i + 0.5) / n_axial * length_m - 0.5 * length_m;
    for (int j = 0; j < n_angle; ++j) {
      const double phi = -0.5 * kPi + kPi * (j + 0.5) / n_angle;
      tmpl.col(i * n_angle + j) =
          initial.point + s * u +
          initial.radius_m * (std::cos(phi) * toward + std::sin(phi) * side);
    }
  }
  PointsAdaptor cloud{target};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  CylinderFit out;
  const double max_d2 = max_correspondence_m * max_correspondence_m;
  for (int it = 0; it < iterations; ++it) {
    Eigen::Matrix3Xd src(3, tmpl.cols()), dst(3, tmpl.cols());
    int n = 0;
    double sq = 0;
    for (int k = 0; k < tmpl.cols(); ++k) {
      const Eigen::Vector3d p = T * Eigen::Vector3d(tmpl.col(k));
      unsigned idx;
      double d2;
      tree.knnSearch(p.data(), 1, &idx, &d2);
      if (d2 > max_d2) continue;
      src.col(n) = p;
      dst.col(n) = target[idx];
      sq += d2;
      ++n;
    }
    if (n < 30) {
      return make_error(ErrorCode::kInvalidArgument,
                        "ICP lost the rod: " + std::to_string(n) + " template points within " +
                            std::to_string(m_to_mm(max_correspondence_m)) +
                            " mm of P' at iteration " + std::to_string(it));
    }
    const Eigen::Matrix4d D = Eigen::umeyama(src.leftCols(n), dst.leftCols(n), false);
    T = Eigen::Isometry3d(D) * T;
    out.rms_m = std::sqrt(sq / n);
    out.points = n;
    out.iterations = it + 1;
    if ((D.block<3, 1>(0, 3)).norm() < 1e-6 &&
        (D.block<3, 3>(0, 0) - Eigen::Matrix3d::Identity()).norm() < 1e-6)
      break;
  }
  out.cylinder.point = T * initial.point;
  out.cylinder.axis = (T.linear() * u).normalized();
  out.cylinder.radius_m = initial.radius_m;
  return out;
}

Result<CylinderFit> fit_cylinder(const std::vector<Eigen::Vector3d>& points,
                                 const Cylinder& initial,
                                 double huber_m,
                                 int max_points,
                                 const Eigen::Vector3d* p_viewer) {
  if (points.size() < 30) {
    return make_error(
        ErrorCode::kInvalidArgument,
        "cylinder fit has " + std::to_string(points.size()) + " points, expected at least 30");
  }
  std::vector<Eigen::Vector3d> pts;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / std::max(1, max_points));
  for (std::size_t i = 0; i < points.size(); i += stride) pts.push_back(points[i]);
  std::vector<double> sqrt_w(pts.size(), 1.0);

  CylinderResidual f;
  f.pts = &pts;
  f.sqrt_w = &sqrt_w;
  // The first rounds fit the geometric residual, which has no branch where a ray misses the
  // cylinder: from a poor start the range residual can shrink r until the limb points drop
  // out (seen at r = 10.6 for a 17 mm rod). The range residual then refines from there.
  f.viewer = nullptr;
  Cylinder current = initial;
  int total_iterations = 0;
  for (int round = 0; round < 4; ++round) {
    if (round == 2) f.viewer = p_viewer;
    f.c0 = current.point;
    f.u0 = current.axis.normalized();
    basis(f.u0, f.e1, f.e2);
    // Huber weights from the current residuals; points beyond 6 scales are dropped
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double r = std::abs(f.residual(pts[i], current));
      sqrt_w[i] = r > 6 * huber_m ? 0.0 : (r <= huber_m ? 1.0 : std::sqrt(huber_m / r));
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
    x[4] = current.radius_m;
    Eigen::NumericalDiff<CylinderResidual> nd(f);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CylinderResidual>> lm(nd);
    lm.parameters.maxfev = 400;
    lm.minimize(x);
    total_iterations += static_cast<int>(lm.iter);
    current = f.cylinder(x);
  }
  if (!(current.radius_m > 0.25 * initial.radius_m && current.radius_m < 4 * initial.radius_m) ||
      !current.point.allFinite() || !current.axis.allFinite()) {
    std::ostringstream m;
    m << "cylinder fit went to radius " << m_to_mm(current.radius_m) << " mm from a start of "
      << m_to_mm(initial.radius_m) << " mm (expected within 4x)";
    return make_error(ErrorCode::kInvalidArgument, m.str());
  }
  CylinderFit out;
  out.cylinder = current;
  out.iterations = total_iterations;
  double sq = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (sqrt_w[i] == 0) continue;
    const double r = f.residual(pts[i], current);
    sq += r * r;
    ++out.points;
  }
  out.rms_m = std::sqrt(sq / std::max(1, out.points));
  return out;
}

}  // namespace ropewrap::perception
