#pragma once
// A hand-made wrap record for the report's tests: what the simulator's truth saw and what
// perception measured.

#include "control/session_record.hpp"

namespace ropewrap::report::testing {

//! A wrap whose true last turn has `front_m` of gap at the front, `over_turn_m` over the turn
//! and `sag_m` of sag, and whose perception measured `measured_gap_m` and h `measured_h_m`.
inline control::WrapRecord truth_wrap(
    double front_m, double over_turn_m, double sag_m, double measured_gap_m, double measured_h_m) {
  control::WrapRecord w;
  w.gap_m = measured_gap_m;
  w.height_m = measured_h_m;
  control::TruthSample t;
  t.gap_at_front_m = front_m;
  t.gap_m = over_turn_m;
  t.sag_m = sag_m;
  w.truth = t;
  return w;
}

}  // namespace ropewrap::report::testing
