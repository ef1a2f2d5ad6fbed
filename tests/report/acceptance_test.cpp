// The truth's verdicts on a wrap: a tight last turn, and perception agreeing with the truth.

#include "report/acceptance.hpp"

#include <gtest/gtest.h>

#include "report/truth_wrap.hpp"

namespace ropewrap::report {
namespace {

constexpr double kD = 0.004;  // the rope's true diameter: tolerances 2 mm (0.5 d) and 6 mm (1.5 d)

control::WrapRecord wrap(double front_m, double over_turn_m, double sag_m) {
  return testing::truth_wrap(front_m, over_turn_m, sag_m, front_m, sag_m);
}

TEST(Acceptance, ALastTurnIsTightWithinHalfARopeAtTheFrontAndOverTheTurnWithoutACrossing) {
  EXPECT_TRUE(tight_by_truth(wrap(0.0019, 0.0019, 0.0059), kD));
  EXPECT_FALSE(tight_by_truth(wrap(0.0021, 0.001, 0.001), kD));  // open at the front
  EXPECT_FALSE(tight_by_truth(wrap(0.0, 0.0021, 0.001), kD));    // open at the back
  EXPECT_FALSE(tight_by_truth(wrap(0.0, 0.0, 0.0061), kD));      // sagging
  control::WrapRecord crossed = wrap(0.0, 0.0, 0.001);
  crossed.truth->crossed = true;
  EXPECT_FALSE(tight_by_truth(crossed, kD));
  control::WrapRecord unknown = wrap(0.0, 0.0, 0.001);
  unknown.truth->gap_m.reset();
  EXPECT_FALSE(tight_by_truth(unknown, kD));
  unknown.truth.reset();
  EXPECT_FALSE(tight_by_truth(unknown, kD));
}

TEST(Acceptance, PerceptionAgreesWithinHalfARopeOfTheFrontGapAndTheSag) {
  control::WrapRecord w = wrap(0.001, 0.005, 0.003);
  w.gap_m = 0.001 + 0.0019;
  w.height_m = 0.003 - 0.0019;
  EXPECT_TRUE(agrees_with_truth(w, kD));
  w.gap_m = 0.001 + 0.0021;
  EXPECT_FALSE(agrees_with_truth(w, kD));
  w.gap_m = 0.001;
  w.height_m = 0.003 + 0.0021;
  EXPECT_FALSE(agrees_with_truth(w, kD));
  w.truth.reset();
  EXPECT_FALSE(agrees_with_truth(w, kD));
}

}  // namespace
}  // namespace ropewrap::report
