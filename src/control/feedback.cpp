#include "control/feedback.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ropewrap::control {

FeedbackState initial_feedback_state(const ControllerConfig& c, double rod_radius_m) {
  FeedbackState s;
  s.radius_m = c.R0_rod_radii * rod_radius_m;
  s.advance_m = c.a0_m;
  return s;
}

bool reach_short_of(double a, const std::optional<double>& reach) {
  return reach && *reach * a > 0 && std::abs(*reach) < std::abs(a);
}

double advance_toward_reach(double asked, const std::optional<double>& reach, double step) {
  if (reach_short_of(asked, reach)) return *reach;
  return asked - std::copysign(std::min(step, std::abs(asked)), asked);
}

double radius_one_step_smaller(const ControllerConfig& c, double rod_radius_m, double radius_m) {
  return std::clamp(
      radius_m - c.R_retry_step_m, c.R_min_rod_radii * rod_radius_m, c.R0_rod_radii * rod_radius_m);
}

namespace {

// The advance's bracket and the arm's reach, seen at one R, do not hold on another helix.
void drop_advance_bracket(FeedbackState& s) {
  s.advance_back_m.reset();
  s.advance_open_m.reset();
  s.advance_reach_m.reset();
  s.advance_bracket_radius_m.reset();
}

bool has_advance_bracket(const FeedbackState& s) {
  return s.advance_back_m || s.advance_open_m || s.advance_reach_m;
}

}  // namespace

FeedbackState on_radius_used(const FeedbackState& state,
                             double radius_used_m,
                             double rope_diameter_m) {
  constexpr double kSameR = 1e-4;  // the search's steps are millimetres
  // a laid R within half a rope of the bracket's is its helix: the search's climb in 2 mm steps
  // laid 21 mm where the bracket was seen at 20.5 (paracord, d 3.2 mm); its 5 mm step down from
  // 23.8 to 18.8 mm (light yarn, d 6.9 mm) is another
  constexpr double kSameHelixRopeDiameters = 0.5;
  FeedbackState s = state;
  // session files before the bracket's R: their bracket was kept for the R asked
  const double seen_at = state.advance_bracket_radius_m.value_or(state.radius_m);
  const bool seen_here =
      std::abs(radius_used_m - seen_at) <= kSameHelixRopeDiameters * rope_diameter_m;
  const bool as_asked = std::abs(radius_used_m - state.radius_m) <= kSameR;
  const bool near = std::abs(radius_used_m - seen_at) <= rope_diameter_m;
  if (!seen_here && !(as_asked && near)) drop_advance_bracket(s);
  s.radius_m = radius_used_m;
  return s;
}

FeedbackStep feedback_step(const ControllerConfig& c,
                           double rod_radius_m,
                           double rope_diameter_m,
                           const FeedbackState& s,
                           const WrapFeedback& w) {
  FeedbackStep out;
  out.next = s;
  std::ostringstream note;
  note.precision(3);
  const double t_R = c.t_R_rope_diameters * rope_diameter_m;
  const double R_min = c.R_min_rod_radii * rod_radius_m, R_max = c.R0_rod_radii * rod_radius_m;
  out.radial_stop = w.height_m <= t_R;
  if (out.radial_stop) {
    note << "h " << 1e3 * w.height_m << " mm <= t_R " << 1e3 * t_R << " mm: R stays "
         << 1e3 * s.radius_m << " mm";
  } else {
    const double q_r_mm = 1e3 * (w.height_m - t_R);
    out.next.radius_m = std::clamp(s.radius_m - c.K_PR_m_per_mm * q_r_mm, R_min, R_max);
    note << "h " << 1e3 * w.height_m << " mm > t_R " << 1e3 * t_R << " mm: R " << 1e3 * s.radius_m
         << " -> " << 1e3 * out.next.radius_m << " mm";
  }
  // a turn laid farther from the previous one than the spiral's advance can put it sprang off a
  // helix too loose to hold it (paracord at R = 1.26 r: 47 mm at a = 20 mm, 2.6 mm at R = r):
  // R goes to the tightest helix, R_min (stepped down 5 mm, 25 of 30 paracord sessions sprang
  // again there)
  const bool sprung =
      !w.crossed && !w.went_back &&
      w.gap_m > std::max(s.advance_m, 0.0) + c.sprung_gap_excess_rope_diameters * rope_diameter_m;
  out.sprung = sprung;
  if (sprung) {
    out.next.radius_m = R_min;
    note << "; the turn sprang (gap " << 1e3 * w.gap_m << " mm at a " << 1e3 * s.advance_m
         << " mm): R -> " << 1e3 * out.next.radius_m << " mm";
  }
  // a turn that went back over earlier ones on a helix looser than the tightest slid over the
  // previous turn when it was released: light-yarn turns at R = 1.26-1.5 r went back 14-23 mm
  // at an a 1 mm below one that left them 3-4 mm open (variant_10_0, 11_3: 7 and 8 wraps of
  // bisecting that cliff), where the physics sweep's light yarn at R = r lies tight from
  // a = -40 to 10 mm, and the paper's system laid R = 1.01 r on Rod1: R goes to R_min
  const bool went_back_loose = w.went_back && !s.radius_min_asked && s.radius_m > R_min + 1e-9;
  if (went_back_loose) {
    out.next.radius_m = R_min;
    note << "; the turn went back at R " << 1e3 * s.radius_m << " mm: R -> "
         << 1e3 * out.next.radius_m << " mm";
  }
  // a crossing flag beside an open gap is a stiff rope's diagonal strand, not turns riding on
  // each other (measured: paracord, true gap 20 mm, flagged crossed): the gap rules
  const bool read_as_gap = w.crossed && !w.went_back && w.q_a >= c.crossed_max_q_a;
  if (read_as_gap)
    note << "; crossing flag with q_a " << w.q_a << " >= " << c.crossed_max_q_a
         << ": read as a gap";
  const bool too_small = w.went_back || (w.crossed && !read_as_gap);
  // the arm's reach stops a the way it was cut from the ask (a reach of 0 as one below it)
  const bool at_reach = s.advance_reach_m && std::abs(s.advance_m - *s.advance_reach_m) < 1e-9;
  const bool reach_above = at_reach && *s.advance_reach_m > 0,
             reach_below = at_reach && !reach_above;
  const bool at_lower = s.advance_m <= c.a_min_m + 1e-9, at_upper = s.advance_m >= c.a_max_m - 1e-9;
  const auto at_what = [](bool reach) { return reach ? "the arm's reach " : "its bound "; };
  const auto within = [](bool reach) { return reach ? "the arm's reach" : "a's bounds"; };
  bool moved = false;  // a changed by a rule this wrap (the bracket may overrule the step)
  if (too_small) {
    out.next.advance_back_m = s.advance_m;
    if (out.next.advance_open_m && *out.next.advance_open_m <= s.advance_m)
      out.next.advance_open_m.reset();
    out.next.advance_stopped = false;
    out.next.q_a_prev.reset();
    if (at_upper || reach_above) {
      out.saturated = true;
      out.at_reach = !at_upper;
      note << "; the last turn " << (w.went_back ? "went back" : "crossed") << " with a at "
           << at_what(!at_upper) << 1e3 * s.advance_m << " mm: the turns do not separate within "
           << within(!at_upper);
    } else if (w.went_back) {
      // the turn lies -gap_m behind where a turn laid beside the previous one would: move the
      // next one forward by that, at least a diameter
      const double step = std::max(rope_diameter_m, -w.gap_m);
      out.next.advance_m = std::clamp(s.advance_m + step, c.a_min_m, c.a_max_m);
      moved = true;
      note << "; the last turn went back over earlier ones (gap " << 1e3 * w.gap_m << " mm): a "
           << 1e3 * s.advance_m << " -> " << 1e3 * out.next.advance_m << " mm";
    } else {
      // the turns cross: the advance was too small; q_a is not defined on crossed turns
      out.next.advance_m = std::clamp(s.advance_m + rope_diameter_m, c.a_min_m, c.a_max_m);
      moved = true;
      note << "; turns cross: a " << 1e3 * s.advance_m << " -> " << 1e3 * out.next.advance_m
           << " mm (+ d)";
    }
  } else if (!s.advance_stopped) {
    const bool zero = w.q_a <= c.q_a_zero;
    // the paper's t_a rule learns a when the gap stops changing; a gap wider than half the rope
    // that stops changing (paracord at R0: q_a 0.93 twice, a 40 mm gap; a yarn variant: 0.347
    // after 0.369, 3 mm at the front and 7.9 mm on average) is not a wrap to keep. At a's bound
    // or the arm's reach such a gap is the limit's doing (saturated); a steady gap up to half the
    // rope there is learnt as anywhere (a chenille variant: 1.3 then 1.8 mm at a = -30 mm, true
    // 1.2 mm at the front and 3.9 mm on average, 0.39 d), a at the limit.
    const bool unchanged = s.q_a_prev && std::abs(w.q_a - *s.q_a_prev) < c.t_a;
    const bool steady = unchanged && w.q_a <= c.steady_max_q_a;
    const bool at_bound = at_lower || at_upper;
    const bool at_limit = at_bound || reach_below;
    // a gap up to half the rope this close above an a whose turn went back or crossed: the next
    // bisection would move a by half the bracket at most (a light-yarn variant: q_a 0.117, true
    // 0.56 mm at the front, 3.3 mm above a turn that went back, d 6.8 mm)
    const double above_back = s.advance_back_m ? s.advance_m - *s.advance_back_m : -1;
    const bool resolved = !zero && w.q_a <= c.steady_max_q_a && above_back > 0 &&
                          above_back <= c.bracket_resolution_rope_diameters * rope_diameter_m;
    if (!zero) {
      out.next.advance_open_m = s.advance_m;
      if (out.next.advance_back_m && *out.next.advance_back_m >= s.advance_m)
        out.next.advance_back_m.reset();
    }
    if (!zero && unchanged && !steady && at_limit) {
      out.saturated = true;
      out.at_reach = !at_bound;
      note << "; q_a " << w.q_a << " steady with a at " << at_what(!at_bound) << 1e3 * s.advance_m
           << " mm: the gap does not close within " << within(!at_bound);
    } else if (zero || steady) {
      out.next.advance_stopped = true;
      note << "; q_a " << w.q_a << (zero ? " = 0" : " steady") << ": a learnt at "
           << (!zero && at_limit ? at_what(!at_bound) : "") << 1e3 * s.advance_m << " mm";
    } else if (resolved) {
      out.next.advance_stopped = true;
      note << "; q_a " << w.q_a << " " << 1e3 * above_back << " mm above "
           << 1e3 * *s.advance_back_m << " mm (too small): a learnt at " << 1e3 * s.advance_m
           << " mm";
    } else {
      out.next.advance_m = std::clamp(s.advance_m - c.K_Pa_m * w.q_a, c.a_min_m, c.a_max_m);
      moved = true;
      note << "; q_a " << w.q_a << ": a " << 1e3 * s.advance_m << " -> " << 1e3 * out.next.advance_m
           << " mm";
    }
    out.next.q_a_prev = w.q_a;
  } else {
    note << "; a stays " << 1e3 * s.advance_m << " mm (learnt), q_a " << w.q_a;
  }
  // a bracket seen on the loose helix does not hold on the tight one (variant_11_3: a = -16.6 mm
  // left 0.1 mm at R 25.9 mm and went back 14 mm at R = r 20.6 mm)
  if (went_back_loose) drop_advance_bracket(out.next);
  if (out.next.radius_m <= R_min + 1e-9) out.next.radius_min_asked = true;
  // the bounds were seen at this wrap's R; the next wrap is asked for a helix more than a rope
  // wider or narrower, where they do not hold (on_radius_used keeps them if it is laid here)
  const bool r_moves = std::abs(out.next.radius_m - s.radius_m) > rope_diameter_m;
  if (has_advance_bracket(out.next)) {
    out.next.advance_bracket_radius_m = s.radius_m;
    if (r_moves)
      note << "; R moves: the advance's bracket holds only where R " << 1e3 * s.radius_m
           << " mm is laid again";
  } else {
    out.next.advance_bracket_radius_m.reset();
  }
  if (moved && !r_moves && out.next.advance_back_m && out.next.advance_open_m) {
    const double lo = *out.next.advance_back_m, hi = *out.next.advance_open_m;
    const bool inside = out.next.advance_m > lo && out.next.advance_m < hi;
    if (too_small || !inside) {
      out.next.advance_m = 0.5 * (lo + hi);
      note << "; between " << 1e3 * lo << " mm (too small) and " << 1e3 * hi << " mm (a gap): a -> "
           << 1e3 * out.next.advance_m << " mm";
    }
  }
  out.converged = out.radial_stop && out.next.advance_stopped && !w.crossed && !sprung;
  out.note = note.str();
  return out;
}

}  // namespace ropewrap::control
