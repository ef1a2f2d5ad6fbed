#pragma once
// The simulator's truth as the wrapping loop's acceptance reads it (docs/control.md), wrap by
// wrap: whether a last turn is tight, and whether perception's measurement agreed with the truth.
// Tolerances are in rope diameters d (the scenario's, not the estimate). The experiment's
// summary counts them over sessions; a session's report states them for its own wraps.

#include "control/session_record.hpp"

namespace ropewrap::report {

//! A tight last turn: gap at most this many d at the front and over the turn.
constexpr double kTightGapRopeDiameters = 0.5;
//! ... and sag at most this many d.
constexpr double kTightSagRopeDiameters = 1.5;
//! Perception agrees: its gap within this many d of the true front gap, its h of the true sag.
constexpr double kAgreeRopeDiameters = 0.5;

//! Whether the wrap's true last turn is tight: gap ≤ 0.5 d at the front and over the turn, sag ≤
//! 1.5 d, no crossing. False without truth or with either gap unknown.
bool tight_by_truth(const control::WrapRecord& wrap, double rope_diameter_m);

//! Whether perception's gap and h lie within 0.5 d of the true front gap and sag. False without
//! truth or with either unknown.
bool agrees_with_truth(const control::WrapRecord& wrap, double rope_diameter_m);

}  // namespace ropewrap::report
