#pragma once
// Settings of the simulated world that are not part of a scenario: numerical model of the
// rope, solver, gripper slot and rendering. Defaults are the ones docs/simulation.md argues
// for (from notes/simulation-findings.md §9–§10 and this project's sweep). SI units.

namespace ropewrap::sim {

struct SimOptions {
  double timestep_s{0.001};          //!< physics step [s]
  double segment_length_m{0.0075};   //!< capsule length of the rope model [m]
  int subchain_bodies{10};           //!< bodies per freejoint-rooted sub-chain
  double damping_time_s{0.05};       //!< bending damping c = k τ [s]
  double inertia_scale{10.0};        //!< rotational inertia inflation (statics unchanged)
  double slot_squeeze{0.25};         //!< pad interference as a fraction of the rope radius
  double slot_radial_play_m{0.004};  //!< radial play between the slot's closing capsules [m]
  double pad_friction{1.0};          //!< gripper pad friction
  double slot_length_m{0.016};       //!< length of the slot along the rope [m]
  double pad_solref_s{0.004};        //!< contact time constant of the slot's pads [s]
  double drag_coefficient{1.2};      //!< air drag C_d on the rope's normal velocity
  double air_density{1.2};           //!< [kg/m³]
  //! l_gp of the fixed section below the rod [m]: the clamp's (the paper's 13 mm), or with
  //! `hold: right_arm` the session's hold depth (control::ControllerConfig::hold_below_rod_m)
  double fixed_below_rod_m{0.013};
  //! The fixed section's end this far along the rod (toward −y) from where it leaves the rod, the
  //! section slanting down to it; with `hold: right_arm` the session's
  //! (control::ControllerConfig::hold_along_rod_m) [m]
  double fixed_along_rod_m{0.0};
  //! The robot's own right gripper takes the fixed section (the session's hold,
  //! planning/fixed_section_hold.hpp): no floating right gripper is drawn, and the right arm's
  //! finger boxes do not touch the rope, whose end the weld holds where the fingers close.
  bool right_arm_holds{false};
  //! Where the rope first meets the rod, measured from the rod's free (+y) end [m]: the left
  //! wrist must pass beyond that end during the spiral (docs/design-notes.md).
  double start_from_free_end_m{0.065};
  bool render{true};                //!< create the offscreen renderer (needed by capture())
  double max_penetration_m{0.001};  //!< rope inside the rod beyond this is a simulation error
};

}  // namespace ropewrap::sim
