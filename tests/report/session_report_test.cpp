// A session's report.html and the truth's verdicts it states, over hand-made session records.

#include "report/session_report.hpp"

#include <gtest/gtest.h>

#include "report/truth_wrap.hpp"

namespace ropewrap::report {
namespace {

constexpr double kD = 0.004;  // the rope's true diameter: tolerances 2 mm (0.5 d) and 6 mm (1.5 d)

control::WrapRecord wrap(int index, double front_m, double over_turn_m, double sag_m) {
  // perception within 0.5 mm of the truth's front gap and sag
  control::WrapRecord w =
      testing::truth_wrap(front_m, over_turn_m, sag_m, front_m + 0.0005, sag_m - 0.000333);
  w.index = index;
  w.advance_m = 0.02;
  w.radius_m = 0.0315;
  w.lprime_m = 0.06;
  w.q_a = 0.1234;
  w.execution_s = 18.667;
  w.sim_wall_s = 11.04;
  return w;
}

ScenarioTruth truth() {
  ScenarioTruth t;
  t.rod_radius_m = 0.021;
  t.rod_length_m = 0.12;
  t.rope_diameter_m = kD;
  return t;
}

control::SessionRecord record(std::vector<control::WrapRecord> wraps) {
  control::SessionRecord r;
  r.scenario = "rod1_rope1";
  r.converged = true;
  r.wraps_to_converge = static_cast<int>(wraps.size());
  r.stop_reason = "converged";
  r.rod_radius_m = 0.02093;
  r.rod_length_m = 0.1187;
  r.rope_diameter_m = 0.00395;
  r.wraps = std::move(wraps);
  return r;
}

bool contains(const std::string& page, const std::string& text) {
  return page.find(text) != std::string::npos;
}

TEST(SessionReport, StatesTheLastTurnsVerdictByTheTruthInMillimetresAndRopeDiameters) {
  const std::string tight = session_report_html(
      record({wrap(1, 0.010, 0.008, 0.003), wrap(2, 0.0004, 0.0012, 0.0036)}), truth());
  EXPECT_TRUE(contains(tight,
                       "The last turn (wrap 2) by the simulator's truth: gap 0.40 mm (0.10 d) at "
                       "the front and 1.20 mm (0.30 d) over the turn, sag 3.60 mm (0.90 d), no "
                       "crossing: <b>tight</b>"))
      << tight;
  const std::string open = session_report_html(record({wrap(1, 0.0004, 0.0028, 0.0036)}), truth());
  EXPECT_TRUE(contains(open, "0.40 mm (0.10 d) at the front and 2.80 mm (0.70 d) over the turn"))
      << open;
  EXPECT_TRUE(contains(open, "<b>not tight</b>"));
}

TEST(SessionReport, CountsTheWrapsWherePerceptionAgreedWithTheTruth) {
  control::WrapRecord off = wrap(2, 0.0004, 0.0012, 0.0036);
  off.gap_m = 0.0004 + 0.0025;  // 0.6 d off the front gap
  const std::string page =
      session_report_html(record({wrap(1, 0.010, 0.008, 0.003), off}), truth());
  EXPECT_TRUE(contains(page, "within 0.5 d of the truth on 1 of 2 wraps")) << page;
}

TEST(SessionReport, CountsTheWrapsToConvergeInTheSingularForOne) {
  EXPECT_TRUE(contains(session_report_html(record({wrap(1, 0.0004, 0.0012, 0.0036)}), truth()),
                       "<b>Converged</b> after 1 wrap."));
  EXPECT_TRUE(contains(
      session_report_html(record({wrap(1, 0.010, 0.008, 0.003), wrap(2, 0.0004, 0.0012, 0.0036)}),
                          truth()),
      "<b>Converged</b> after 2 wraps."));
}

TEST(SessionReport, WritesNumbersWithFixedDecimalsAndTheRodsTrueLength) {
  const std::string page = session_report_html(record({wrap(1, 0.0004, 0.0012, 0.0036)}), truth());
  EXPECT_TRUE(contains(page, "<td>rod length [mm]</td><td>118.7</td><td>120.0</td>")) << page;
  EXPECT_TRUE(contains(page, "<td>rod radius [mm]</td><td>20.93</td><td>21.00</td>"));
  EXPECT_TRUE(contains(page, "<td>0.123</td>"));  // q_a
  EXPECT_TRUE(contains(page, "<td>18.7</td>"));   // the robot's time [s]
  EXPECT_FALSE(contains(page, "18.667"));
  EXPECT_FALSE(contains(page, "e+0"));  // no exponent in any cell
}

TEST(SessionReport, ShowsEachWrapsFramesAndTheDrapeLaidAgainAfterAnUnwrap) {
  control::WrapRecord second = wrap(2, 0.0004, 0.0012, 0.0036);
  second.unwrapped_before = true;
  const std::string page =
      session_report_html(record({wrap(1, 0.010, 0.008, 0.003), second}), truth());
  EXPECT_TRUE(contains(page, "src=\"initial/color.png\""));
  EXPECT_TRUE(contains(page, "src=\"wrap_01/color.png\""));
  EXPECT_TRUE(contains(page, "src=\"wrap_01/debug/wrap_overlay.png\""));
  EXPECT_FALSE(contains(page, "src=\"wrap_01_unwrapped/color.png\""));
  EXPECT_TRUE(contains(page, "src=\"wrap_02_unwrapped/color.png\""));
  EXPECT_TRUE(contains(page, "src=\"wrap_02/debug/wrap_overlay.png\""));
}

TEST(SessionReport, NeedsNoNetworkAndEscapesTheControllersNote) {
  control::WrapRecord w = wrap(1, 0.0004, 0.0012, 0.0036);
  w.note = "h 2.28 mm <= t_R 4.73 mm & a -> 1 mm";
  const std::string page = session_report_html(record({w}), truth());
  EXPECT_TRUE(contains(page, "h 2.28 mm &lt;= t_R 4.73 mm &amp; a -&gt; 1 mm"));
  EXPECT_FALSE(contains(page, "<script"));
  EXPECT_FALSE(contains(page, "src=\"http"));
  EXPECT_FALSE(contains(page, "href=\"http"));
}

}  // namespace
}  // namespace ropewrap::report
