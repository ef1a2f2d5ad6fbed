#include "report/experiment_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "report/acceptance.hpp"

namespace ropewrap::report {
namespace {

constexpr double kComputationTargetMs = 50, kWallTargetS = 20;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double max_of(const std::vector<double>& v) {
  return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

// Whether, on each rod, the stiffest rope's sessions learnt an a below every other session's.
void compare_learnt_advances(const std::vector<ExperimentSession>& sessions, ExperimentSummary& s) {
  struct Learnt {
    std::string name;
    double ei, a;
  };
  std::map<std::pair<long, long>, std::vector<Learnt>> by_rod;  // radius, length [0.1 mm]
  for (const ExperimentSession& e : sessions) {
    if (!e.record.converged || e.record.wraps.empty() || !(e.rod_radius_m > 0)) continue;
    by_rod[{std::lround(e.rod_radius_m * 1e4), std::lround(e.rod_length_m * 1e4)}].push_back(
        {e.name, e.rope_bending_stiffness_Nm2, e.record.wraps.back().advance_m});
  }
  for (const auto& [rod, learnt] : by_rod) {
    double stiffest = 0;
    for (const Learnt& l : learnt) stiffest = std::max(stiffest, l.ei);
    const Learnt* highest_stiff = nullptr;  // the stiffest rope's highest a
    const Learnt* lowest_other = nullptr;   // the other ropes' lowest a
    for (const Learnt& l : learnt) {
      if (l.ei == stiffest) {
        if (!highest_stiff || l.a > highest_stiff->a) highest_stiff = &l;
      } else if (!lowest_other || l.a < lowest_other->a) {
        lowest_other = &l;
      }
    }
    if (!lowest_other) continue;  // one rope only on this rod
    ++s.rods_compared;
    if (highest_stiff->a < lowest_other->a) {
      ++s.rods_ordered;
      continue;
    }
    std::ostringstream m;
    m.precision(3);
    m << "r " << 0.1 * static_cast<double>(rod.first) << " mm: " << highest_stiff->name << " "
      << 1e3 * highest_stiff->a << " mm not below " << lowest_other->name << " "
      << 1e3 * lowest_other->a << " mm";
    s.not_ordered.push_back(m.str());
  }
}

}  // namespace

ExperimentSummary summarise_experiment(const std::vector<ExperimentSession>& sessions) {
  ExperimentSummary s;
  std::vector<double> computation_ms, wall_s;
  for (const ExperimentSession& e : sessions) {
    const control::SessionRecord& r = e.record;
    const double d = e.true_rope_diameter_m;
    ++s.sessions;
    if (r.converged && !r.wraps.empty()) {
      ++s.converged;
      s.most_wraps_to_converge =
          std::max(s.most_wraps_to_converge, r.wraps_to_converge.value_or(0));
      if (tight_by_truth(r.wraps.back(), d)) {
        ++s.tight;
      } else {
        s.not_tight.push_back(e.name);
      }
    } else {
      s.not_converged.push_back(e.name);
    }
    for (const control::WrapRecord& w : r.wraps) {
      ++s.wraps;
      if (w.truth) {
        ++s.wraps_with_truth;
        if (agrees_with_truth(w, d)) {
          ++s.wraps_agreeing;
        } else {
          s.disagreeing.push_back(e.name + " wrap " + std::to_string(w.index));
        }
      }
      computation_ms.push_back(w.grasp_ms + w.motion_ms + w.feedback_ms);
      wall_s.push_back(w.sim_wall_s);
      if (w.sim_wall_s <= kWallTargetS) ++s.wraps_within_wall_target;
    }
  }
  compare_learnt_advances(sessions, s);
  s.computation_ms_median = median(computation_ms);
  s.computation_ms_max = max_of(computation_ms);
  s.wall_s_median = median(wall_s);
  s.wall_s_max = max_of(wall_s);
  return s;
}

std::string experiment_summary_markdown(const ExperimentSummary& s) {
  std::ostringstream m;
  m.precision(3);
  const auto of = [](int k, int n) { return std::to_string(k) + " of " + std::to_string(n); };
  m << "\n## Acceptance measures\n\n"
    << "| measure | target | measured |\n|---|---|---|\n"
    << "| sessions converged (both stop rules) | all | " << of(s.converged, s.sessions) << " |\n"
    << "| wraps to converge, at most | 5 (goal 4) | " << s.most_wraps_to_converge << " |\n"
    << "| converged and tight by the truth: last turn's gap <= " << kTightGapRopeDiameters
    << " d at the front and over the turn, sag <= " << kTightSagRopeDiameters
    << " d, no crossing | all converged | " << of(s.tight, s.converged) << " |\n"
    << "| perception's gap and h within " << kAgreeRopeDiameters
    << " d of the truth | 90 % of wraps | " << of(s.wraps_agreeing, s.wraps_with_truth);
  if (s.wraps_with_truth > 0) m << " (" << 100.0 * s.wraps_agreeing / s.wraps_with_truth << " %)";
  m << " |\n"
    << "| on each rod, the stiffest rope's learnt a below the other ropes' (the paper: the "
       "paracord's below the yarns') | every rod | "
    << of(s.rods_ordered, s.rods_compared) << " rods |\n"
    << "| computation per wrap (grasp + motion + feedback) | <= " << kComputationTargetMs
    << " ms | median " << s.computation_ms_median << ", at most " << s.computation_ms_max
    << " ms |\n"
    << "| simulated wall time per wrap | <= " << kWallTargetS << " s | median " << s.wall_s_median
    << ", at most " << s.wall_s_max << " s; " << of(s.wraps_within_wall_target, s.wraps)
    << " wraps within |\n\n"
    << "The times are this machine's, with the experiment's sessions running side by side.\n";
  const auto list = [&](const char* what, const std::vector<std::string>& names) {
    if (names.empty()) return;
    m << "\n" << what << ":";
    for (std::size_t i = 0; i < names.size(); ++i) m << (i == 0 ? " " : ", ") << names[i];
    m << "\n";
  };
  list("Not converged", s.not_converged);
  list("Converged, not tight", s.not_tight);
  list("Perception off the truth", s.disagreeing);
  list("Stiffest rope's a not below the others'", s.not_ordered);
  return m.str();
}

}  // namespace ropewrap::report
