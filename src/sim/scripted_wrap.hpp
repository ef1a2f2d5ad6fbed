#pragma once
// The scripted wrap of the floating-gripper mode (`ropewrap sim-wrap`): the paper's canonical
// motion without a robot arm, so the rope physics can be tested before IK exists.
//
// From a SimWorld whose gripper holds the rope at the spiral's θ = 0 point: settle; follow
// eq. `spiral` (θ ramped 0 → 2π with a cosine profile, the gripper turning with θ); the paper's
// release — slide straight down along the rope keeping the orientation, open, withdraw; settle.
// The spiral's axial origin is the departure point B of the initial layout.

#include <functional>

#include "core/result.hpp"
#include "planning/spiral_path.hpp"
#include "sim/sim_world.hpp"

namespace ropewrap::sim {

struct WrapScript {
  double settle_s{0.5};        //!< before the spiral [s]
  double spiral_s{6.0};        //!< duration of θ: 0 → 2π [s]
  double slide_m{0.15};        //!< release slide down the rope [m]
  double slide_s{2.0};         //!< [s]
  double withdraw_s{0.5};      //!< open gripper moves away [s]
  double final_settle_s{2.0};  //!< after release [s]

  double total_s() const { return settle_s + spiral_s + slide_s + withdraw_s + final_settle_s; }
};

struct WrapOutcome {
  WrapMetrics metrics;        //!< after the final settle
  WrapMetrics at_spiral_end;  //!< at θ = 2π, before the release
  double sim_time_s{0};       //!< simulated duration of the script [s]
  double wall_time_s{0};      //!< wall-clock time it took [s]
  double max_contacts{0};     //!< most contacts in one step
};

//! Runs the script. `observer(t)`, when given, is called after the commands of every step
//! (e.g. to record frames). Errors: kRopeLost (the rope left the slot during the spiral or the
//! slide, with the time and the distance seen), and SimWorld::advance's kSimulationError.
Result<WrapOutcome> run_scripted_wrap(SimWorld& world,
                                      const planning::SpiralParams& spiral,
                                      const WrapScript& script = {},
                                      const std::function<void(double)>& observer = nullptr);

}  // namespace ropewrap::sim
