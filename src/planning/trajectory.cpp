#include "planning/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/Splines>

namespace ropewrap::planning {
namespace {

using Spline1 = Eigen::Spline<double, 1, 3>;

struct PathSplines {
  std::vector<Spline1> joints;  // one per joint, all on the same knots
  // q, q' and q'' (with respect to s) at s. Spline::derivatives per joint would compute the same
  // basis function derivatives once per joint (a third of a wrap's motion planning:
  // BM_MotionGeneration 23.7 -> 15.0 ms without it); they are computed once and combined with
  // each joint's control points by Eigen's own expression, so the values are bit-identical to
  // derivatives(s, 2).
  void eval(double s, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const {
    const Spline1& first = joints.front();
    const Eigen::DenseIndex p = first.degree(), span = first.span(s);
    const auto basis = first.basisFunctionDerivatives<Eigen::Dynamic>(s, 3);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Eigen::Block<const Spline1::ControlPointVectorType, 1, 4> ctrl(
          joints[j].ctrls(), 0, span - p, 1, p + 1);
      double* out[3] = {&q[j], &dq[j], &ddq[j]};
      for (int k = 0; k < 3; ++k) {
        const Eigen::Replicate<decltype(basis.row(k)), 1, 1> weights(basis.row(k));
        *out[k] = (weights * ctrl).rowwise().sum()(0);
      }
    }
  }
};

// quintic time scaling and its derivatives with respect to τ
double s_of(double t) { return t * t * t * (10 - 15 * t + 6 * t * t); }
double ds_of(double t) { return 30 * t * t * (1 - 2 * t + t * t); }
double dds_of(double t) { return 60 * t - 180 * t * t + 120 * t * t * t; }

}  // namespace

std::vector<std::size_t> points_to_check(const JointTrajectory& t, double max_step_rad) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    if (out.empty() || i + 1 == t.points.size() ||
        (t.points[i].q - t.points[out.back()].q).cwiseAbs().maxCoeff() > max_step_rad) {
      out.push_back(i);
    }
  }
  return out;
}

JointTrajectory reversed(const JointTrajectory& t) {
  JointTrajectory out;
  out.joint_names = t.joint_names;
  const double T = t.duration_s();
  out.points.reserve(t.points.size());
  for (auto p = t.points.rbegin(); p != t.points.rend(); ++p) {
    out.points.push_back({T - p->time_s, p->q, -p->qd, p->qdd});
  }
  return out;
}

Eigen::VectorXd position_at(const JointTrajectory& t, double t_s) {
  const auto& pts = t.points;
  if (t_s <= pts.front().time_s) return pts.front().q;
  if (t_s >= pts.back().time_s) return pts.back().q;
  const auto next = std::upper_bound(
      pts.begin(), pts.end(), t_s, [](double v, const TrajectoryPoint& p) { return v < p.time_s; });
  const TrajectoryPoint& a = *(next - 1);
  const TrajectoryPoint& b = *next;
  const double h = b.time_s - a.time_s;
  const double u = (t_s - a.time_s) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a.q + (u3 - 2 * u2 + u) * h * a.qd + (-2 * u3 + 3 * u2) * b.q +
         (u3 - u2) * h * b.qd;
}

Result<JointTrajectory> time_parameterise(const std::vector<std::string>& names,
                                          const std::vector<Eigen::VectorXd>& knots,
                                          const Eigen::VectorXd& vmax,
                                          const TimingOptions& o) {
  const int n = static_cast<int>(names.size());
  if (knots.size() < 2)
    return make_error(ErrorCode::kInvalidArgument, "a trajectory needs at least 2 knots");
  if (vmax.size() != n || !(vmax.array() > 0).all()) {
    return make_error(ErrorCode::kInvalidArgument,
                      "velocity limits: expected " + std::to_string(n) + " positive values");
  }
  if (!(o.speed_scale > 0 && o.speed_scale <= 1) || !(o.max_acceleration_rad_s2 > 0) ||
      !(o.sample_dt_s > 0)) {
    return make_error(ErrorCode::kInvalidArgument,
                      "timing: expected 0 < speed_scale <= 1, positive acceleration and dt");
  }
  for (std::size_t k = 0; k < knots.size(); ++k) {
    if (knots[k].size() != n || !knots[k].allFinite()) {
      return make_error(
          ErrorCode::kInvalidArgument,
          "knot " + std::to_string(k) + " has not " + std::to_string(n) + " finite joint values");
    }
  }
  // chord-length parameter; repeated knots are merged
  std::vector<Eigen::VectorXd> pts{knots.front()};
  std::vector<double> s{0};
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const double step = (knots[k] - pts.back()).norm();
    if (step < 1e-9) continue;
    s.push_back(s.back() + step);
    pts.push_back(knots[k]);
  }
  JointTrajectory out;
  out.joint_names = names;
  if (pts.size() == 1) {  // no motion
    out.points.push_back({0.0, pts[0], Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)});
    return out;
  }
  // a cubic needs 4 points: a shorter path is resampled along its polyline (Eigen's degree-1
  // and -2 splines return zero higher derivatives, which would time the path at ~0 s)
  if (pts.size() < 4) {
    std::vector<Eigen::VectorXd> dense;
    std::vector<double> ds;
    for (int i = 0; i < 4; ++i) {
      const double target = s.back() * i / 3.0;
      std::size_t k = 1;
      while (k + 1 < s.size() && s[k] < target) ++k;
      const double f = (target - s[k - 1]) / (s[k] - s[k - 1]);
      dense.push_back(pts[k - 1] + std::clamp(f, 0.0, 1.0) * (pts[k] - pts[k - 1]));
      ds.push_back(target);
    }
    pts = std::move(dense);
    s = std::move(ds);
  }
  const double total = s.back();
  Eigen::RowVectorXd u(static_cast<int>(s.size()));
  for (std::size_t k = 0; k < s.size(); ++k) u[static_cast<int>(k)] = s[k] / total;
  PathSplines path;
  const int degree = 3;
  for (int j = 0; j < n; ++j) {
    Eigen::RowVectorXd v(static_cast<int>(pts.size()));
    for (std::size_t k = 0; k < pts.size(); ++k) v[static_cast<int>(k)] = pts[k][j];
    path.joints.push_back(Eigen::SplineFitting<Spline1>::Interpolate(v, degree, u));
  }
  // shortest T: with T = 1, q̇ = q' ṡ and q̈ = q'' ṡ² + q' s̈; then scale
  const Eigen::VectorXd vlim = o.speed_scale * vmax;
  const double alim = o.speed_scale * o.max_acceleration_rad_s2;
  Eigen::VectorXd q(n), dq(n), ddq(n);
  double T = 1e-3;
  // checked at even τ and exactly at the spline's knots, where its q'' has its kinks
  const int checks = std::max(120, o.check_samples_per_knot * static_cast<int>(pts.size()));
  std::vector<double> taus;
  for (int i = 0; i <= checks; ++i) taus.push_back(static_cast<double>(i) / checks);
  const auto knots_s = path.joints.front().knots();  // the B-spline's knots (all joints share them)
  for (int k = 0; k < knots_s.size(); ++k) {
    double lo = 0, hi = 1;  // s_of is increasing: bisect s_of(τ) = knot
    for (int it = 0; it < 40; ++it)
      (s_of(0.5 * (lo + hi)) < knots_s[k] ? lo : hi) = 0.5 * (lo + hi);
    taus.push_back(0.5 * (lo + hi));
  }
  for (const double tau : taus) {
    path.eval(s_of(tau), q, dq, ddq);
    const double sd = ds_of(tau), sdd = dds_of(tau);
    for (int j = 0; j < n; ++j) {
      T = std::max(T, std::abs(dq[j] * sd) / vlim[j]);
      T = std::max(T, std::sqrt(std::abs(ddq[j] * sd * sd + dq[j] * sdd) / alim));
    }
  }
  T *= 1.02;  // peaks between the checked samples
  const int steps = std::max(1, static_cast<int>(std::ceil(T / o.sample_dt_s)));
  for (int i = 0; i <= steps; ++i) {
    const double t = std::min(T, i * o.sample_dt_s);
    const double tau = t / T;
    path.eval(s_of(tau), q, dq, ddq);
    const double sd = ds_of(tau) / T, sdd = dds_of(tau) / (T * T);
    out.points.push_back({t, q, dq * sd, ddq * sd * sd + dq * sdd});
  }
  // the ends are the knots exactly
  out.points.front().q = knots.front();
  out.points.back().q = knots.back();
  return out;
}

}  // namespace ropewrap::planning
