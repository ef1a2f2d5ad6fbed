#pragma once
// Inverse kinematics of one arm, TRAC-IK class (Beeson & Ames 2015; not packaged for Debian):
// a Newton solver on the twist error with joint wrapping and random restarts, and NLopt's SLSQP
// on the squared twist error with the analytic gradient -J^T e, run on one deadline. On two
// cores the two are interleaved attempt by attempt in one thread (no thread start-up per
// query, no contention with the simulator): Newton from the seed, SLSQP from the seed, then
// both from seeded random configurations until one converges or the deadline passes. The
// deadline is checked inside every iteration.
//
// Convergence is TRAC-IK's: every component of the twist error (position [m], rotation
// vector [rad], base frame) within `tolerance`. Solve types: Speed returns the first solution;
// Distance keeps solving until the deadline and returns the solution nearest the seed. In the
// paper's 6-joint mode one joint (YuMi's axis 6) is prescribed and the others are solved.
// Every answer lies inside the joint limits; random restarts draw from a generator seeded by
// `IkOptions::random_seed`, so a query that finishes before its deadline is reproducible. With
// `IkOptions::max_attempts` set, a query also ends after that many attempts; when the deadline
// is then only a safety net, the answer no longer depends on how busy the machine is.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "core/pose.hpp"
#include "core/result.hpp"
#include "planning/arm_model.hpp"

namespace ropewrap::planning {

enum class IkSolveType { kSpeed, kDistance };

struct IkOptions {
  double tolerance{1e-5};   //!< per twist component [m, rad]
  double timeout_s{0.005};  //!< deadline per query [s]
  IkSolveType solve_type{IkSolveType::kSpeed};
  std::uint64_t random_seed{1};  //!< restarts' generator
  int newton_iterations{60};     //!< per Newton attempt
  int slsqp_evaluations{200};    //!< per SLSQP attempt
  int max_attempts{0};           //!< > 0: also stop after this many attempts (0: the deadline only)
};

//! The paper's 6-joint mode: joint `index` (chain order) held at `value_rad`.
struct FixedJoint {
  int index{6};
  double value_rad{0};
};

struct IkSolution {
  Eigen::VectorXd q;
  double max_error{0};  //!< largest twist component at q
  int attempts{0};
  std::string solver;  //!< "newton" or "slsqp"
};

class IkSolver {
 public:
  explicit IkSolver(ArmModel arm, IkOptions options = {});
  ~IkSolver();
  IkSolver(IkSolver&&) noexcept;
  IkSolver& operator=(IkSolver&&) noexcept;

  //! Joint values reaching `T_base_tip` from `seed` (size dof()). Errors: kInvalidArgument (a
  //! non-finite target, a seed of the wrong size, or a fixed joint out of range or outside its
  //! limits), kUnreachable (no solution before the deadline or within max_attempts: names the
  //! best error reached, the attempts made and the time taken).
  Result<IkSolution> solve(const Pose& T_base_tip,
                           const Eigen::VectorXd& seed,
                           const std::optional<FixedJoint>& fixed = std::nullopt) const;

  const ArmModel& arm() const;
  const IkOptions& options() const;

  struct Impl;  //!< KDL and NLopt state (ik_solver.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ropewrap::planning
