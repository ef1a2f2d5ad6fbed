// Example 3: the paper's feedback law on its own. After each wrap perception reports the
// valley height h below the rod and the gap ratio q_a between the last two turns; the
// controller updates R_{n+1} = R_n − K_PR·(h − t_R) and a_{n+1} = a_n − K_Pa·q_a with the
// bounds and rules of config/default.yaml, until both stop rules hold. The measurements here
// are those of the simulated Rod1 x Rope1 session (docs/control.md): a first turn 13.8 mm
// from the previous one, then a tight one. (There the planner had lowered R to 26.5 mm, where
// the arm can lay the spiral; with no planner here R starts and stays at R₀ = 1.5 r.)
//
//   build/bin/example_03_feedback_loop

#include <iostream>

#include "control/controller_config.hpp"
#include "control/feedback.hpp"
#include "core/data_paths.hpp"
#include "core/units.hpp"

using namespace ropewrap;

int main() {
  auto config = control::load_controller_config(data_path("config/default.yaml"));
  if (!config) {
    std::cerr << "example_03: " << config.error().brief() << "\n";
    return 1;
  }
  const double rod_radius_m = 0.021, rope_diameter_m = 0.007;
  control::FeedbackState state = control::initial_feedback_state(config.value(), rod_radius_m);

  // what perception measured after each wrap: h, q_a, crossed, went back, the gap
  const control::WrapFeedback wraps[] = {
      {mm_to_m(5.35), 0.666, false, false, mm_to_m(13.8)},
      {mm_to_m(3.48), 0.008, false, false, mm_to_m(0.06)},
  };
  int n = 0;
  for (const control::WrapFeedback& measured : wraps) {
    const double R = state.radius_m, a = state.advance_m;
    const control::FeedbackStep step =
        control::feedback_step(config.value(), rod_radius_m, rope_diameter_m, state, measured);
    std::cout << "wrap " << ++n << " at R " << m_to_mm(R) << " mm, a " << m_to_mm(a)
              << " mm: " << step.note << (step.converged ? " -> converged" : "") << "\n";
    state = step.next;
    if (step.converged) return 0;
  }
  std::cerr << "example_03: the wraps given did not converge\n";
  return 1;
}
