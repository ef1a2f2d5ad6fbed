// The acceptance measures of an experiment over hand-made session records.

#include "report/experiment_summary.hpp"

#include <gtest/gtest.h>

#include <tuple>

#include "report/truth_wrap.hpp"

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
  control::WrapRecord w = testing::truth_wrap(front_m, gap_m, sag_m, measured_gap_m, measured_h_m);
  w.grasp_ms = 0.25 * computation_ms;
  w.motion_ms = 0.5 * computation_ms;
  w.feedback_ms = 0.25 * computation_ms;
  w.sim_wall_s = wall_s;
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

// the converged session `name` on a rod of radius `r_m` (120 mm long), its rope of stiffness
// `ei`, which learnt the advance `a_m`
ExperimentSession learnt(std::string name, double r_m, double ei, double a_m) {
  control::WrapRecord w = wrap(0, 0, 0.002, 0, 0.002, 10, 10);
  w.advance_m = a_m;
  ExperimentSession s = session(std::move(name), true, {w});
  s.rod_radius_m = r_m;
  s.rod_length_m = 0.12;
  s.rope_bending_stiffness_Nm2 = ei;
  return s;
}

TEST(ExperimentSummary, OnEachRodTheStiffestRopesLearntAdvanceIsComparedWithTheOthers) {
  constexpr double kParacord = 6e-5, kYarn = 2e-7, kChenille = 8e-7;  // EI [N m²]
  std::vector<ExperimentSession> sessions{
      // the paper's Rod1 on an AVX-512 host: the paracord learnt -1.93 mm, the light yarn -2.95
      learnt("rod1_rope1", 0.021, kYarn, -0.00295),
      learnt("rod1_rope2", 0.021, kChenille, 0.020),
      learnt("rod1_rope3", 0.021, kParacord, -0.00193),
      // Rod2: the paracord's -24.6 mm below both yarns'
      learnt("rod2_rope1", 0.017, kYarn, 0.011),
      learnt("rod2_rope2", 0.017, kChenille, 0.020),
      learnt("rod2_rope3", 0.017, kParacord, -0.0246),
      // a rod with one rope, and a session that did not converge: nothing to compare
      learnt("variant_1_0", 0.0159, kYarn, 0.0115),
      session("variant_1_1", false, {wrap(0, 0, 0.002, 0, 0.002, 10, 10)}),
  };
  sessions.back().rod_radius_m = 0.0159;
  sessions.back().rod_length_m = 0.12;
  sessions.back().rope_bending_stiffness_Nm2 = kParacord;
  const ExperimentSummary s = summarise_experiment(sessions);
  EXPECT_EQ(std::make_tuple(s.rods_compared, s.rods_ordered), std::make_tuple(2, 1));
  EXPECT_EQ(s.not_ordered,
            std::vector<std::string>{"r 21 mm: rod1_rope3 -1.93 mm not below rod1_rope1 -2.95 mm"});
  const std::string md = experiment_summary_markdown(s);
  EXPECT_NE(md.find("below the yarns') | every rod | 1 of 2 rods |"), std::string::npos) << md;
  EXPECT_NE(md.find("\nStiffest rope's a not below the others': r 21 mm: rod1_rope3"),
            std::string::npos)
      << md;
}

TEST(ExperimentSummary, TheMarkdownNamesEachMeasureItsTargetAndTheNumbers) {
  // 12 sessions, 12 converged, in 5 wraps at most, 12 tight; 30 wraps, 30 with a truth, 29
  // agreeing; computation median 26.3, most 42.6 ms; wall median 21.1, most 41.8 s, 10 within;
  // 2 rods compared, both ordered
  ExperimentSummary s{12,
                      12,
                      5,
                      12,
                      30,
                      30,
                      29,
                      26.3,
                      42.6,
                      21.1,
                      41.8,
                      10,
                      {},
                      {},
                      {"variant_1_5 wrap 4"},
                      2,
                      2,
                      {}};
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
  EXPECT_NE(md.find("| every rod | 2 of 2 rods |"), std::string::npos) << md;
  EXPECT_NE(md.find("\nPerception off the truth: variant_1_5 wrap 4\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("Not converged"), std::string::npos) << md;  // no list where none missed
  s.not_converged = {"rod1_rope3", "variant_2_5"};
  EXPECT_NE(experiment_summary_markdown(s).find("\nNot converged: rod1_rope3, variant_2_5\n"),
            std::string::npos);
}

}  // namespace
}  // namespace ropewrap::report
