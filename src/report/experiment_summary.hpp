#pragma once
// How an experiment's sessions measure against the project's acceptance targets for the
// wrapping loop (docs/control.md): how many converged and in how many wraps, whether the
// converged helices are tight by the simulator's truth, how often perception's gap and sag
// agreed with that truth, whether on each rod the stiffest rope learnt the lowest advance (the
// paper: the paracord's a below the yarns'), and the computation and simulated wall time per
// wrap.
// `ropewrap experiment` writes it under its tables; the numbers come from the sessions' records.

#include <string>
#include <vector>

#include "control/session_record.hpp"

namespace ropewrap::report {

struct ExperimentSession {
  std::string name;
  control::SessionRecord record;
  double true_rope_diameter_m{0};  //!< the scenario's d (the truth's tolerances are in d)
  //! The scenario's rod (0: unknown) and rope bending stiffness EI [N m²]: converged sessions
  //! on rods of the same radius and length (to 0.1 mm) compare their ropes' learnt advances.
  double rod_radius_m{0}, rod_length_m{0};
  double rope_bending_stiffness_Nm2{0};
};

struct ExperimentSummary {
  int sessions{0};
  int converged{0};
  int most_wraps_to_converge{0};  //!< over the converged sessions; 0 when none converged
  //! Converged sessions whose last turn has a true gap ≤ 0.5 d at the front and over the
  //! turn, a true sag ≤ 1.5 d and no crossing.
  int tight{0};
  int wraps{0};
  int wraps_with_truth{0};
  //! Wraps whose measured gap lies within 0.5 d of the true gap at the front (what the camera
  //! sees) and whose measured h within 0.5 d of the true sag.
  int wraps_agreeing{0};
  //! grasp + motion + feedback per wrap [ms]; 0 without wraps
  double computation_ms_median{0}, computation_ms_max{0};
  double wall_s_median{0}, wall_s_max{0};  //!< simulated wall time per wrap [s]
  int wraps_within_wall_target{0};         //!< ≤ 20 s
  //! Which ones missed: session names, and "name wrap N" for the wraps that disagreed.
  std::vector<std::string> not_converged, not_tight, disagreeing;
  //! Rods with converged sessions of ropes of different stiffness, and those among them where
  //! every session of the stiffest rope learnt an a below every other session's; the others as
  //! "r 21 mm: rod1_rope3 -1.93 mm not below rod1_rope1 -2.95 mm".
  int rods_compared{0}, rods_ordered{0};
  std::vector<std::string> not_ordered;
};

//! The measures over `sessions` (sessions without wraps count as not converged).
ExperimentSummary summarise_experiment(const std::vector<ExperimentSession>& sessions);

//! A Markdown section: one row per measure, its target and what was measured, then which
//! sessions and wraps missed.
std::string experiment_summary_markdown(const ExperimentSummary& summary);

}  // namespace ropewrap::report
