#include "report/acceptance.hpp"

#include <cmath>

namespace ropewrap::report {
namespace {

bool within(const std::optional<double>& x, double limit) { return x && *x <= limit; }

}  // namespace

bool tight_by_truth(const control::WrapRecord& wrap, double d) {
  if (!wrap.truth) return false;
  const control::TruthSample& t = *wrap.truth;
  return within(t.gap_at_front_m, kTightGapRopeDiameters * d) &&
         within(t.gap_m, kTightGapRopeDiameters * d) &&
         within(t.sag_m, kTightSagRopeDiameters * d) && !t.crossed;
}

bool agrees_with_truth(const control::WrapRecord& wrap, double d) {
  if (!wrap.truth) return false;
  const control::TruthSample& t = *wrap.truth;
  return t.gap_at_front_m && t.sag_m &&
         std::abs(wrap.gap_m - *t.gap_at_front_m) <= kAgreeRopeDiameters * d &&
         std::abs(wrap.height_m - *t.sag_m) <= kAgreeRopeDiameters * d;
}

}  // namespace ropewrap::report
