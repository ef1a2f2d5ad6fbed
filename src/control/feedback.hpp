#pragma once
// The paper's feedback controller (§IV-D), one wrap at a time:
//   R_{n+1} = R_n − K_PR·(h − t_R), radial stop when h ≤ t_R (t_R = 1.5 d);
//   a_{n+1} = a_n − K_Pa·q_a, advance stop when q_a = 0 or |q_a,n − q_a,n−1| < t_a, after which
//   a is no longer updated — the latter only for q_a ≤ steady_max_q_a (a gap no wider than
//   half the rope, q_a = g / (g + d)): a wide gap that stops changing is not a learnt advance.
// Added to what the authors' code did: R and a are clamped to their configured bounds, and a
// wrap whose turns cross (q_a means nothing there) backs a off by one rope diameter — unless
// the gap ratio is large at the same time (crossed_max_q_a), which is a stiff rope's diagonal
// strand beside an open gap, and the gap rule applies. A last turn that went back over earlier
// ones (it lies on the fixed section's side: the measured gap is negative) raises a by how far
// it went back, −gap, at least one diameter. A wrap flagged crossed never converges.
// A steady gap wider than half the rope while a sits at one of its bounds is not a gap a could
// still close: the bound, not the rope, stopped a (`saturated`), and the session ends without
// convergence; so is a turn that went back or crossed with a already at its upper bound. A
// steady gap up to half the rope at a bound is learnt there, as anywhere. A turn laid farther from
// the previous one than the spiral could put it (gap > max(a, 0) + sprung_gap_excess · d) sprang
// off a helix too loose to hold it: R goes to its lower bound R_min (the tightest helix; after
// a 5 mm step most paracord turns sprang again), the wrap does not converge, and `sprung` tells
// the session to unwrap it. A turn that went back over earlier ones on a helix looser than R_min
// slid over the previous turn when it was released: R goes to R_min too, and the bracket, seen
// on the loose helix, is dropped — once R_min has been asked for (`radius_min_asked`), neither.
// The advance is also bracketed by what the wraps showed: the last a whose turn left an open gap
// (too large) and the last a whose turn crossed or went back (too small). Between them, a step
// of the paper's law that would leave the bracket, and every crossing or went-back step (those
// are this project's rules, not the paper's), go to the bracket's middle instead: a stiff rope
// whose gap jumps with a (paracord: q_a 0.92 at a = 20 mm) made the law's 37 mm steps swing
// between an open gap and a turn gone back. Evidence against a bound (a gap at or below the
// too-small a, or the reverse) replaces it. The bracket belongs to the R its wraps were laid at
// (`advance_bracket_radius_m`): when R is asked to move by more than a rope diameter, by the
// radial rule or after a turn that sprang, the step does not bisect it, and the next wrap drops
// it unless the L′/R search lays it at that R again (on_radius_used).
// Where the arm could not lay the a asked (the session then lays the nearest a toward 0 that it
// can: `advance_reach_m`), that a is a bound too, the way it was cut: a steady gap wider than
// half the rope with a at a reach below zero, or a turn that went back or crossed with a at one
// above, is `saturated`.
// The reach is dropped with the bracket.
// A gap up to half the rope left by an a at most bracket_resolution_rope_diameters (d/2) above
// the bracket's too-small bound is learnt there: another bisection would move a by d/4 at most.

#include <optional>
#include <string>

#include "control/controller_config.hpp"

namespace ropewrap::control {

//! What perception measured after a wrap.
struct WrapFeedback {
  double height_m{0};  //!< h: the last wrap's valley below the rod's lower edge
  double q_a{0};       //!< S_g / (S_g + S_r)
  bool crossed{false};
  //! crossed with the last turn on the fixed section's side of earlier ones
  bool went_back{false};
  double gap_m{0};  //!< the measured gap between the last two turns (negative: went back)
};

//! The controller's memory between wraps.
struct FeedbackState {
  double radius_m{0};   //!< R for the next wrap
  double advance_m{0};  //!< a for the next wrap
  std::optional<double> q_a_prev;
  bool advance_stopped{false};           //!< a is learnt (latched)
  std::optional<double> advance_open_m;  //!< the last a whose turn left an open gap (a too large)
  //! the last a whose turn crossed or went back (a too small)
  std::optional<double> advance_back_m;
  //! The a the arm laid when it could not lay the a asked: the farthest it reached that way from 0
  //! (set by the session; the side of 0 it lies on is the way it was cut)
  std::optional<double> advance_reach_m;
  //! The R of the wraps that saw the bracket and the reach (set by feedback_step with them)
  std::optional<double> advance_bracket_radius_m;
  //! feedback_step has asked for R's lower bound (latched): a turn that goes back after it, on
  //! whatever R the L′/R search lays for that ask, does not send R there again or drop the bracket
  bool radius_min_asked{false};
};

struct FeedbackStep {
  FeedbackState next;
  bool radial_stop{false};  //!< h ≤ t_R on this wrap
  bool converged{false};    //!< both stop rules hold and the turns do not cross
  bool saturated{false};  //!< a at a bound and the rope asks to go past it: the gap does not close
  bool at_reach{false};   //!< saturated at the arm's reach (advance_reach_m), not at a's bound
  bool sprung{false};     //!< the turn sprang off a helix too loose to hold it (R stepped down)
  std::string note;       //!< what changed and why, for the log
};

//! The controller's first state: R₀ = R0_rod_radii · r, a₀.
FeedbackState initial_feedback_state(const ControllerConfig& config, double rod_radius_m);

//! R one R_retry_step_m (the paper's 5 mm) smaller than `radius_m`, within R's bounds
//! [R_min_rod_radii, R0_rod_radii] · r: before a spiral on the initial drape that lost the rope
//! runs again.
double radius_one_step_smaller(const ControllerConfig& config,
                               double rod_radius_m,
                               double radius_m);

//! Whether `reach_m` lies strictly between `advance_m` and 0: the arm's reach falls short of it.
bool reach_short_of(double advance_m, const std::optional<double>& reach_m);

//! The a to plan when the spiral at `asked_m` cannot be laid: `reach_m` when it falls short of
//! `asked_m` (the arm laid it on an earlier wrap), else `asked_m` moved toward 0 by `step_m` (to 0
//! at most). Precondition: step_m > 0.
double advance_toward_reach(double asked_m, const std::optional<double>& reach_m, double step_m);

//! `state` for the feedback on a wrap laid at `radius_used_m` (also what a wrap about to be
//! planned at the R asked may use): that R, with the advance's bracket and the arm's reach dropped
//! as seen on another helix unless `radius_used_m` lies within half `rope_diameter_m` of the R they
//! were seen at, or is the R asked and within `rope_diameter_m` of it. The search's own steps
//! (5 mm down, 2 up) can lay either: 18.8 mm for 23.8 after an unwrap is another helix (a light
//! yarn, d 6.9 mm: a bound from 23.8 held a to 1 mm steps while three turns went back 14–18 mm);
//! 21 mm where 17 was asked, next to a bracket seen at 20.5, is the bracket's (the right arm's
//! hold 60 mm deep, paracord on a 17 mm rod: with the bracket dropped each time, a swung between
//! −13 and +24.5 mm for 8 wraps).
FeedbackState on_radius_used(const FeedbackState& state,
                             double radius_used_m,
                             double rope_diameter_m);

//! One update from the wrap just done with `state`'s R and a. `rope_diameter_m` sets t_R.
FeedbackStep feedback_step(const ControllerConfig& config,
                           double rod_radius_m,
                           double rope_diameter_m,
                           const FeedbackState& state,
                           const WrapFeedback& measured);

}  // namespace ropewrap::control
