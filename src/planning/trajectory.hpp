#pragma once
// Time parameterisation (issue: smooth joint trajectories through the IK knots, velocities and
// accelerations inside the limits, no step at the start, positions, velocities and times in
// every point).
//
// The knots are joined by a C2 cubic interpolating spline per joint (Eigen's Splines module)
// over a chord-length path parameter s ∈ [0, 1]; s(t) is the quintic 10τ³ − 15τ⁴ + 6τ⁵,
// τ = t / T, so velocity and acceleration are zero at both ends. The duration T is the
// shortest for which every joint stays within speed_scale × its URDF velocity limit and
// speed_scale × max_acceleration at every sample (exact: q̇ scales with 1/T, q̈ with 1/T²).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace ropewrap::planning {

struct TrajectoryPoint {
  double time_s{0};
  Eigen::VectorXd q;    //!< [rad]
  Eigen::VectorXd qd;   //!< [rad/s]
  Eigen::VectorXd qdd;  //!< [rad/s²]
};

struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<TrajectoryPoint> points;
  double duration_s() const { return points.empty() ? 0.0 : points.back().time_s; }
};

struct TimingOptions {
  double speed_scale{0.5};              //!< fraction of the velocity and acceleration limits
  double max_acceleration_rad_s2{6.0};  //!< per joint (URDF has none) [rad/s²]
  double sample_dt_s{0.02};             //!< spacing of the output points [s]
  int check_samples_per_knot{12};       //!< where the limits are checked along s (at least 120)
};

//! Indices of the points to test along a trajectory (collisions, say): the first, the last, and
//! every point where some joint has moved more than `max_step_rad` since the last one picked.
std::vector<std::size_t> points_to_check(const JointTrajectory& trajectory, double max_step_rad);

//! Joint positions at time `t_s` (clamped to the trajectory's span): the cubic Hermite curve
//! through the two neighbouring points' positions and velocities, so a controller or the
//! simulator stepping faster than the points are spaced gets a C1 motion. Precondition: at
//! least one point.
Eigen::VectorXd position_at(const JointTrajectory& trajectory, double t_s);

//! The same path run backwards in the same time: q(T − t), velocities negated, accelerations
//! kept (the second derivative of q(T − t) is q̈(T − t)). It stays inside the limits and the
//! collision checks of the forward motion, so it is the safe way back from where that motion ended.
JointTrajectory reversed(const JointTrajectory& trajectory);

//! Errors: kInvalidArgument (fewer than 2 knots, sizes that disagree with the names or limits,
//! non-finite knots, a speed scale outside (0, 1], non-positive limits).
Result<JointTrajectory> time_parameterise(const std::vector<std::string>& joint_names,
                                          const std::vector<Eigen::VectorXd>& knots,
                                          const Eigen::VectorXd& max_velocity,
                                          const TimingOptions& options = {});

}  // namespace ropewrap::planning
