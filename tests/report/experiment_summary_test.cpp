// The acceptance measures of an experiment over hand-made session records.

#include "report/experiment_summary.hpp"

#include <gtest/gtest.h>

#include <tuple>

namespace ropewrap::report {
namespace {

constexpr double kD = 0.004;  // the rope's true diameter: tolerances 2 mm (0.5 d) and 6 mm (1.5 d)

control::WrapRecord wrap(double gap_m,
                         double front_m,
                         double sag_m,
                         double measured_gap_m,
                         double measured_h_m,
                         double computation_ms,
                         double wall_s) {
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

ExperimentSession session(std::string name,
                          bool converged,
                          std::vector<control::WrapRecord> wraps) {
  ExperimentSession s;
  s.name = std::move(name);
  s.record.converged = converged;
  if (converged) s.record.wraps_to_converge = static_cast<int>(wraps.size());
  for (std::size_t i = 0; i < wraps.size(); ++i) wraps[i].index = static_cast<int>(i) + 1;
  s.record.wraps = std::move(wraps);
  s.true_rope_diameter_m = kD;
  return s;
}

TEST(ExperimentSummary, CountsConvergedTightAndAgreeingByTheTruthsTolerancesInDiameters) {
  const std::vector<ExperimentSession> sessions{
      // converged in 3 wraps, last turn tight (1.9 mm over the turn, sag 5.9 mm); its first
      // wrap's measured gap is 2.1 mm off the truth's front gap: the one disagreement
      session("a",
              true,
              {wrap(0.012, 0.012, 0.003, 0.0141, 0.003, 20, 15),
               wrap(0.004, 0.004, 0.004, 0.004, 0.005, 30, 25),
               wrap(0.0019, 0.0001, 0.0059, 0.0002, 0.0059, 40, 18)}),
      // converged in 1 wrap but its turn is 2.1 mm open over the turn: not tight
      session("b", true, {wrap(0.0021, 0.001, 0.003, 0.001, 0.003, 10, 12)}),
      // not converged: its wraps count for agreement and times only
      session("c", false, {wrap(0.02, 0.02, 0.01, 0.02, 0.0119, 60, 30)}),
  };
  const ExperimentSummary s = summarise_experiment(sessions);
  // sessions, converged, most wraps to converge, tight, wraps, with a truth, agreeing, within 20 s
  EXPECT_EQ(std::make_tuple(s.sessions,
                            s.converged,
                            s.most_wraps_to_converge,
                            s.tight,
                            s.wraps,
                            s.wraps_with_truth,
                            s.wraps_agreeing,
                            s.wraps_within_wall_target),
            std::make_tuple(3, 2, 3, 1, 5, 5, 4, 3));
  // computation 10, 20, 30, 40, 60 ms and wall 12, 15, 18, 25, 30 s per wrap (exact in binary)
  EXPECT_EQ(
      std::make_tuple(s.computation_ms_median, s.computation_ms_max, s.wall_s_median, s.wall_s_max),
      std::make_tuple(30.0, 60.0, 18.0, 30.0));
  EXPECT_EQ(s.not_converged, std::vector<std::string>{"c"});
  EXPECT_EQ(s.not_tight, std::vector<std::string>{"b"});
  EXPECT_EQ(s.disagreeing, std::vector<std::string>{"a wrap 1"});
}

TEST(ExperimentSummary, ACrossedLastTurnOrOneWithoutTruthIsNotTight) {
  control::WrapRecord crossed = wrap(0, 0, 0.002, 0, 0.002, 10, 10);
  crossed.truth->crossed = true;
  control::WrapRecord unseen = wrap(0, 0, 0.002, 0, 0.002, 10, 10);
  unseen.truth.reset();
  const ExperimentSummary s = summarise_experiment(
      {session("crossed", true, {crossed}), session("unseen", true, {unseen})});
  // converged, tight, wraps, with a truth, agreeing
  EXPECT_EQ(std::make_tuple(s.converged, s.tight, s.wraps, s.wraps_with_truth, s.wraps_agreeing),
            std::make_tuple(2, 0, 2, 1, 1));
  EXPECT_EQ(s.not_tight, (std::vector<std::string>{"crossed", "unseen"}));
}

TEST(ExperimentSummary, TheMarkdownNamesEachMeasureItsTargetAndTheNumbers) {
  // 12 sessions, 12 converged, in 5 wraps at most, 12 tight; 30 wraps, 30 with a truth, 29
  // agreeing; computation median 26.3, most 42.6 ms; wall median 21.1, most 41.8 s, 10 within
  ExperimentSummary s{
      12, 12, 5, 12, 30, 30, 29, 26.3, 42.6, 21.1, 41.8, 10, {}, {}, {"variant_1_5 wrap 4"}};
  const std::string md = experiment_summary_markdown(s);
  EXPECT_NE(md.find("| sessions converged (both stop rules) | all | 12 of 12 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| wraps to converge, at most | 5 (goal 4) | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("no crossing | all converged | 12 of 12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 90 % of wraps | 29 of 30 (96.7 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| <= 50 ms | median 26.3, at most 42.6 ms |"), std::string::npos) << md;
  EXPECT_NE(md.find("| <= 20 s | median 21.1, at most 41.8 s; 10 of 30 wraps within |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("\nPerception off the truth: variant_1_5 wrap 4\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("Not converged"), std::string::npos) << md;  // no list where none missed
  s.not_converged = {"rod1_rope3", "variant_2_5"};
  EXPECT_NE(experiment_summary_markdown(s).find("\nNot converged: rod1_rope3, variant_2_5\n"),
            std::string::npos);
}

}  // namespace
}  // namespace ropewrap::report
