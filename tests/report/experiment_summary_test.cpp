// The acceptance measures of an experiment over hand-made session records.

#include "report/experiment_summary.hpp"

#include <gtest/gtest.h>

namespace ropewrap::report {
namespace {

constexpr double kD = 0.004;  // the rope's true diameter: tolerances 2 mm (0.5 d) and 6 mm (1.5 d)

control::WrapRecord wrap(double gap_m, double front_m, double sag_m, double measured_gap_m, double measured_h_m,
                         double computation_ms, double wall_s) {
  control::WrapRecord w;
  w.gap_m = measured_gap_m;
  w.height_m = measured_h_m;
  w.grasp_ms = 0.25 * computation_ms;
  w.motion_ms = 0.5 * computation_ms;
  w.feedback_ms = 0.25 * computation_ms;
  w.sim_wall_s = wall_s;
  control::TruthSample t;
  t.gap_m = gap_m;
  t.gap_at_front_m = front_m;
  t.sag_m = sag_m;
  w.truth = t;
  return w;
}

ExperimentSession session(std::string name, bool converged, std::vector<control::WrapRecord> wraps) {
  ExperimentSession s;
  s.name = std::move(name);
  s.record.converged = converged;
  if (converged) s.record.wraps_to_converge = static_cast<int>(wraps.size());
  s.record.wraps = std::move(wraps);
  s.true_rope_diameter_m = kD;
  return s;
}

TEST(ExperimentSummary, CountsConvergedTightAndAgreeingByTheTruthsTolerancesInDiameters) {
  const std::vector<ExperimentSession> sessions{
      // converged in 3 wraps, last turn tight (1.9 mm over the turn, sag 5.9 mm); its first
      // wrap's measured gap is 2.1 mm off the truth's front gap: the one disagreement
      session("a", true,
              {wrap(0.012, 0.012, 0.003, 0.0141, 0.003, 20, 15), wrap(0.004, 0.004, 0.004, 0.004, 0.005, 30, 25),
               wrap(0.0019, 0.0001, 0.0059, 0.0002, 0.0059, 40, 18)}),
      // converged in 1 wrap but its turn is 2.1 mm open over the turn: not tight
      session("b", true, {wrap(0.0021, 0.001, 0.003, 0.001, 0.003, 10, 12)}),
      // not converged: its wraps count for agreement and times only
      session("c", false, {wrap(0.02, 0.02, 0.01, 0.02, 0.0119, 60, 30)}),
  };
  const ExperimentSummary s = summarise_experiment(sessions);
  EXPECT_EQ(s.sessions, 3);
  EXPECT_EQ(s.converged, 2);
  EXPECT_EQ(s.most_wraps_to_converge, 3);
  EXPECT_EQ(s.tight, 1);
  EXPECT_EQ(s.wraps, 5);
  EXPECT_EQ(s.wraps_with_truth, 5);
  EXPECT_EQ(s.wraps_agreeing, 4);
  EXPECT_DOUBLE_EQ(s.computation_ms_median, 30);
  EXPECT_DOUBLE_EQ(s.computation_ms_max, 60);
  EXPECT_DOUBLE_EQ(s.wall_s_median, 18);
  EXPECT_DOUBLE_EQ(s.wall_s_max, 30);
  EXPECT_EQ(s.wraps_within_wall_target, 3);
}

TEST(ExperimentSummary, ACrossedLastTurnOrOneWithoutTruthIsNotTight) {
  control::WrapRecord crossed = wrap(0, 0, 0.002, 0, 0.002, 10, 10);
  crossed.truth->crossed = true;
  control::WrapRecord unseen = wrap(0, 0, 0.002, 0, 0.002, 10, 10);
  unseen.truth.reset();
  const ExperimentSummary s =
      summarise_experiment({session("crossed", true, {crossed}), session("unseen", true, {unseen})});
  EXPECT_EQ(s.converged, 2);
  EXPECT_EQ(s.tight, 0);
  EXPECT_EQ(s.wraps, 2);
  EXPECT_EQ(s.wraps_with_truth, 1);
  EXPECT_EQ(s.wraps_agreeing, 1);
}

TEST(ExperimentSummary, TheMarkdownNamesEachMeasureItsTargetAndTheNumbers) {
  ExperimentSummary s;
  s.sessions = 12;
  s.converged = 12;
  s.most_wraps_to_converge = 5;
  s.tight = 12;
  s.wraps = 30;
  s.wraps_with_truth = 30;
  s.wraps_agreeing = 29;
  s.computation_ms_median = 26.3;
  s.computation_ms_max = 42.6;
  s.wall_s_median = 21.1;
  s.wall_s_max = 41.8;
  s.wraps_within_wall_target = 10;
  const std::string md = experiment_summary_markdown(s);
  EXPECT_NE(md.find("| sessions converged (both stop rules) | all | 12 of 12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| wraps to converge, at most | 5 (goal 4) | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("no crossing | all converged | 12 of 12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 90 % of wraps | 29 of 30 (96.7 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| <= 50 ms | median 26.3, at most 42.6 ms |"), std::string::npos) << md;
  EXPECT_NE(md.find("| <= 20 s | median 21.1, at most 41.8 s; 10 of 30 wraps within |"), std::string::npos) << md;
}

}  // namespace
}  // namespace ropewrap::report
