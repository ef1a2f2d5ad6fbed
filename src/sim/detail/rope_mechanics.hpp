#pragma once
// Rope forces MuJoCo does not model by itself (private to src/sim):
//  * the bending/twist spring and damper at each junction between two sub-chains (the chains
//    are joined by `connect` constraints, which transmit no moment);
//  * the frictional (elastoplastic) bending couple: the elastic part of every bend is capped at
//    κ_y·l, and bending beyond it moves the spring's rest angle, so a wound rope takes a set as
//    real yarn and braided cord do (Grosberg-type bending hysteresis, docs/simulation.md);
//  * air drag on each segment's normal velocity.
// The junction springs and drag are applied through mjcb_passive (process-global, so models
// register here and the callback dispatches by model pointer); the plastic update runs after
// every step on the model's joint spring references.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace ropewrap::sim::detail {

struct RopeMechanicsParams {
  double segment_length_m{0.0075};
  double rope_diameter_m{0.007};
  double bending_stiffness_Nm2{2e-7};
  double yield_curvature_per_m{40};  //!< 0 = purely elastic
  double damping_time_s{0.05};
  double air_density{1.2};
  double drag_coefficient{1.2};
};

class RopeMechanics {
 public:
  //! Resolves the rope's bodies and hinges in `model` (names from scene_xml.hpp) and registers
  //! the passive callback for it. `segments` is the rope's body count.
  RopeMechanics(const mjModel* model,
                int segments,
                int subchain_bodies,
                const RopeMechanicsParams& params);
  ~RopeMechanics();
  RopeMechanics(const RopeMechanics&) = delete;
  RopeMechanics& operator=(const RopeMechanics&) = delete;

  //! Caps every elastic bend at κ_y·l by moving rest angles; call after each mj_step.
  void update_plastic_set(mjModel* model, const mjData* data);

  //! Adds junction spring-dampers and air drag to d->qfrc_passive (the mjcb_passive body).
  void apply_passive(const mjModel* model, mjData* data) const;

  //! The junctions' plastic rest rotations (w, x, y, z each), and back (the hinges' rest
  //! angles live in the model's qpos_spring). Precondition of the setter: the size it returned.
  std::vector<double> junction_rests() const;
  void set_junction_rests(const std::vector<double>& wxyz);

  //! World positions of the N+1 segment end points.
  std::vector<Eigen::Vector3d> nodes(const mjData* data) const;

 private:
  struct Junction {
    int a, b;                 // body ids
    Eigen::Quaterniond rest;  // rest rotation of b relative to a
    double c_bend, c_twist;   // clamped dampers
  };
  const mjModel* model_;
  RopeMechanicsParams p_;
  double k_{0};
  std::vector<int> body_;
  std::vector<int>
      hinge_qpos_;  // qpos address of the y hinge of segment i (z follows), −1 at roots
  std::vector<Junction> junctions_;
};

}  // namespace ropewrap::sim::detail
