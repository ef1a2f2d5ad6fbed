#pragma once
// Ground-truth wrap metrics, computed from the rope's centreline geometry (the simulator is the
// truth here; perception never sees these). Pure functions: they also run on hand-built shapes.
//
// In the rod frame (spiral_path.hpp) a centreline point is (ρ cos φ, y, −ρ sin φ): φ is the
// wrap angle (the paper's θ: A at φ = π, the top at 3π/2, B at 2π), unwrapped along the rope.
// A point touches the rod when ρ ≤ r_rod + r + max(8 mm, 1.2 d). A *top crossing* is where φ
// passes 3π/2 mod 2π while touching; each full turn adds one. The *last wrap* is the rope
// between the last two top crossings; the *newest turn* is the last 2π of rope on the rod before
// it leaves, and the gap compares it with the rope one turn earlier at the same angle.

#include <optional>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace ropewrap::sim {

struct RodGeometry {
  Pose T_world_rod{Pose::Identity()};
  double radius_m{0.021};
  double length_m{0.28};
};

struct WrapMetrics {
  double winding_rad{0};  //!< Σ|Δφ| where the rope lies on the rod (lift ≤ 1 mm + d/10)
  std::vector<double> crossing_axial_m;  //!< rod-frame y of each top crossing, in rope order
  std::optional<double> pitch_m;         //!< mean axial spacing Δy of the last two turns
  std::optional<double> gap_m;           //!< signed axial gap of the last two turns, Δy − d
                                         //!< averaged over the newest turn (+ = along the
                                         //!< advance, the rod's +y)
  std::optional<double> gap_at_top_m;  //!< the same at the top only: last two crossings' Δy − d
  std::optional<double> gap_at_front_m;  //!< the same at the front (φ = 2πk, the camera's side):
                                         //!< the last two front passes' Δy − d, what a camera sees
                                         //!< (passes on the rod, and that of a turn whose top
                                         //!< crossing lay on it however far it sprang off)
  std::optional<double> sag_m;             //!< rod's lower edge to the last wrap's lowest
                                           //!< centreline point (paper's h; tight = r)
  std::optional<double> max_radial_gap_m;  //!< last wrap's largest lift off the rod
  bool crossed{false};                     //!< a turn crosses or rides on the previous one
  double fixed_shift_m{0};                 //!< how far the fixed section's tangent point moved
  double min_clearance_m{0};               //!< smallest ρ − (r_rod + r); < 0 = inside the rod

  //! Whole turns after the drape (crossings − 1, ≥ 0).
  int turns() const {
    return crossing_axial_m.empty() ? 0 : static_cast<int>(crossing_axial_m.size()) - 1;
  }
  //! JSON object with the DESIGN §3.3 keys in mm and degrees (null where undefined), plus
  //! gap_at_top_mm, gap_at_front_mm, turns, max_radial_gap_mm, min_clearance_mm and
  //! crossing_axial_mm.
  std::string to_json() const;
};

//! Metrics of a rope centreline (world points, rope order from the fixed end). `fixed_index`
//! and `p_world_fixed_initial` name the centreline point at the fixed section's tangent point
//! and where it started, for fixed_shift.
WrapMetrics compute_wrap_metrics(const std::vector<Eigen::Vector3d>& centreline_world,
                                 const RodGeometry& rod,
                                 double rope_diameter_m,
                                 int fixed_index,
                                 const Eigen::Vector3d& p_world_fixed_initial);

}  // namespace ropewrap::sim
