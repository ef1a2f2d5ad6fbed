#include "planning/ik_solver.hpp"

#include <nlopt.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>
#include <sstream>

#include "core/units.hpp"
#include "planning/detail/kdl_chain.hpp"

namespace ropewrap::planning {

using Clock = std::chrono::steady_clock;

struct IkSolver::Impl {
  ArmModel arm;
  IkOptions options;
  // KDL solvers keep internal state: one set per solver instance (IkSolver is not shared
  // between threads)
  mutable KDL::ChainFkSolverPos_recursive fk;
  mutable KDL::ChainJntToJacSolver jac;
  mutable KDL::JntArray jq;
  mutable KDL::Jacobian J;

  Impl(ArmModel a, IkOptions o)
      : arm(std::move(a)),
        options(o),
        fk(arm.chain().chain),
        jac(arm.chain().chain),
        jq(arm.dof()),
        J(arm.dof()) {}

  //! Twist error target ⊖ FK(q) in the base frame: (p_t - p, rotation vector of R_t R^T).
  Eigen::Matrix<double, 6, 1> error(const Eigen::VectorXd& q, const KDL::Frame& target) const {
    jq.data = q;
    KDL::Frame F;
    fk.JntToCart(jq, F);
    const KDL::Twist t = KDL::diff(F, target);
    Eigen::Matrix<double, 6, 1> e;
    e << t.vel.x(), t.vel.y(), t.vel.z(), t.rot.x(), t.rot.y(), t.rot.z();
    return e;
  }
  const Jacobian& jacobian(const Eigen::VectorXd& q) const {
    jq.data = q;
    jac.JntToJac(jq, J);
    return J.data;
  }
};

namespace {

struct Query {
  const IkSolver::Impl* s;
  KDL::Frame target;
  std::vector<int> free;  // indices of the solved joints
  Eigen::VectorXd full;   // scratch: all joints
  Clock::time_point deadline;
  double tol;
};

bool converged(const Eigen::Matrix<double, 6, 1>& e, double tol) {
  return e.cwiseAbs().maxCoeff() <= tol;
}

//! Brings revolute joints that left their range back by ±2π when that fits, else clamps.
void wrap_into_limits(Eigen::VectorXd& q, const ArmModel& arm) {
  for (int i = 0; i < q.size(); ++i) {
    const double lo = arm.lower()[i], hi = arm.upper()[i];
    if (q[i] > hi && q[i] - 2 * kPi >= lo) q[i] -= 2 * kPi;
    if (q[i] < lo && q[i] + 2 * kPi <= hi) q[i] += 2 * kPi;
    q[i] = std::clamp(q[i], lo, hi);
  }
}

//! Damped Newton on the free joints; true when converged (q holds the answer).
bool newton(Query& Q, Eigen::VectorXd& q, int iterations) {
  const ArmModel& arm = Q.s->arm;
  const int n = static_cast<int>(Q.free.size());
  Eigen::MatrixXd Jf(6, n);
  for (int it = 0; it < iterations; ++it) {
    if (Clock::now() > Q.deadline) return false;
    const auto e = Q.s->error(q, Q.target);
    if (converged(e, Q.tol)) return true;
    const Jacobian& J = Q.s->jacobian(q);
    for (int k = 0; k < n; ++k) Jf.col(k) = J.col(Q.free[k]);
    // damped least squares: dq = J^T (J J^T + λ² I)^-1 e
    const Eigen::Matrix<double, 6, 6> A =
        Jf * Jf.transpose() + 1e-8 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::VectorXd dq = Jf.transpose() * A.ldlt().solve(e);
    const Eigen::VectorXd before = q;
    for (int k = 0; k < n; ++k) q[Q.free[k]] += dq[k];
    wrap_into_limits(q, arm);
    if ((q - before).norm() < 1e-12) return false;  // stuck on a limit or in a local minimum
  }
  return converged(Q.s->error(q, Q.target), Q.tol);
}

double slsqp_objective(unsigned n, const double* x, double* grad, void* data) {
  auto* Q = static_cast<Query*>(data);
  for (unsigned k = 0; k < n; ++k) Q->full[Q->free[k]] = x[k];
  const auto e = Q->s->error(Q->full, Q->target);
  if (grad) {
    const Jacobian& J = Q->s->jacobian(Q->full);
    for (unsigned k = 0; k < n; ++k) grad[k] = -J.col(Q->free[k]).dot(e);
  }
  return 0.5 * e.squaredNorm();
}

//! SLSQP on ½|e|² within the limits; true when converged.
bool slsqp(Query& Q, Eigen::VectorXd& q, int evaluations) {
  const ArmModel& arm = Q.s->arm;
  const unsigned n = static_cast<unsigned>(Q.free.size());
  const double remaining = std::chrono::duration<double>(Q.deadline - Clock::now()).count();
  if (remaining <= 0) return false;
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
  std::vector<double> lo(n), hi(n), x(n);
  for (unsigned k = 0; k < n; ++k) {
    lo[k] = arm.lower()[Q.free[k]];
    hi[k] = arm.upper()[Q.free[k]];
    x[k] = std::clamp(q[Q.free[k]], lo[k], hi[k]);
  }
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, slsqp_objective, &Q);
  nlopt_set_stopval(opt, 0.5 * Q.tol * Q.tol);
  nlopt_set_ftol_abs(opt, 1e-16);
  nlopt_set_xtol_abs1(opt, 1e-12);
  nlopt_set_maxeval(opt, evaluations);
  nlopt_set_maxtime(opt, remaining);
  Q.full = q;
  double f = 0;
  nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);
  for (unsigned k = 0; k < n; ++k) q[Q.free[k]] = x[k];
  return converged(Q.s->error(q, Q.target), Q.tol);
}

}  // namespace

IkSolver::IkSolver(ArmModel arm, IkOptions options)
    : impl_(std::make_unique<Impl>(std::move(arm), options)) {}
IkSolver::~IkSolver() = default;
IkSolver::IkSolver(IkSolver&&) noexcept = default;
IkSolver& IkSolver::operator=(IkSolver&&) noexcept = default;
const ArmModel& IkSolver::arm() const { return impl_->arm; }
const IkOptions& IkSolver::options() const { return impl_->options; }

Result<IkSolution> IkSolver::solve(const Pose& T_base_tip,
                                   const Eigen::VectorXd& seed,
                                   const std::optional<FixedJoint>& fixed) const {
  const ArmModel& arm = impl_->arm;
  const int dof = arm.dof();
  if (!T_base_tip.matrix().allFinite())
    return make_error(ErrorCode::kInvalidArgument, "IK target pose is not finite");
  if (seed.size() != dof || !seed.allFinite()) {
    return make_error(ErrorCode::kInvalidArgument,
                      "IK seed has " + std::to_string(seed.size()) + " finite values, expected " +
                          std::to_string(dof));
  }
  Query Q;
  Q.s = impl_.get();
  Q.target = detail::to_kdl(T_base_tip);
  Q.tol = impl_->options.tolerance;
  const Clock::time_point t0 = Clock::now();
  Q.deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(impl_->options.timeout_s));
  Eigen::VectorXd start = seed;
  wrap_into_limits(start, arm);
  for (int i = 0; i < dof; ++i) {
    if (!fixed || fixed->index != i) Q.free.push_back(i);
  }
  if (fixed) {
    if (fixed->index < 0 || fixed->index >= dof || !std::isfinite(fixed->value_rad) ||
        fixed->value_rad < arm.lower()[fixed->index] ||
        fixed->value_rad > arm.upper()[fixed->index]) {
      std::ostringstream m;
      m << "fixed joint " << fixed->index << " at " << fixed->value_rad
        << " rad: expected a joint index below " << dof << " and a value within its limits";
      return make_error(ErrorCode::kInvalidArgument, m.str());
    }
    start[fixed->index] = fixed->value_rad;
  }
  std::mt19937_64 rng(impl_->options.random_seed);
  const auto random_q = [&]() {
    Eigen::VectorXd q = start;
    for (int i : Q.free)
      q[i] = std::uniform_real_distribution<double>(arm.lower()[i], arm.upper()[i])(rng);
    return q;
  };
  const bool distance = impl_->options.solve_type == IkSolveType::kDistance;
  std::optional<IkSolution> best;
  double best_distance = 1e300;
  double best_error = 1e300;
  int attempt = 0;
  Eigen::VectorXd from = start;
  const int max_attempts = impl_->options.max_attempts;
  while (Clock::now() < Q.deadline && (max_attempts <= 0 || attempt < max_attempts)) {
    const bool use_newton = attempt % 2 == 0;
    if (attempt >= 2 && use_newton) from = random_q();
    Eigen::VectorXd q = from;
    const bool ok = use_newton ? newton(Q, q, impl_->options.newton_iterations)
                               : slsqp(Q, q, impl_->options.slsqp_evaluations);
    ++attempt;
    const double err = Q.s->error(q, Q.target).cwiseAbs().maxCoeff();
    best_error = std::min(best_error, err);
    if (!ok || !arm.within_limits(q)) continue;
    const double dist = (q - seed).squaredNorm();
    if (!best || dist < best_distance) {
      best = IkSolution{q, err, attempt, use_newton ? "newton" : "slsqp"};
      best_distance = dist;
    }
    if (!distance) break;
  }
  if (!best) {
    std::ostringstream m;
    m.precision(3);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    m << "IK found no solution in " << attempt << " attempts (" << ms << " ms; limits "
      << impl_->options.timeout_s * 1e3 << " ms";
    if (max_attempts > 0) m << ", " << max_attempts << " attempts";
    m << "): best twist error " << best_error << ", tolerance " << Q.tol;
    return make_error(ErrorCode::kUnreachable, m.str());
  }
  best->attempts = attempt;
  return *best;
}

}  // namespace ropewrap::planning
