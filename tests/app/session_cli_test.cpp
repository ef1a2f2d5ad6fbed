// `ropewrap sim` end to end in the simulator: a session on a paper scenario writes DESIGN
// §3.3's result.json and a report, and a killed session resumed from its folder ends with the
// same result.json as one that ran through; `ropewrap experiment` runs the paper's six scenes
// and tabulates them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scenario_variants.hpp"
#include "testing/cli_run.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap {
namespace {
namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string paper(const std::string& name) {
  return std::string(ROPEWRAP_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml";
}

// Numbers equal to 1e-9 relative (the physics restarts from a saved state: the last bits of a
// sum may differ), everything else exactly.
void expect_same(const nlohmann::json& a, const nlohmann::json& b, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-9 * std::max(1.0, std::abs(x)))
        << where << ": " << x << " vs " << y;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << where;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (auto it = a.begin(); it != a.end(); ++it) {
      ASSERT_TRUE(b.contains(it.key())) << where << "." << it.key();
      expect_same(it.value(), b[it.key()], where + "." + it.key());
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << where;
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same(a[i], b[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

class SessionCli : public testing::TempDirTest {
 protected:
  // Writes `scenario_text` and runs one wrap of it into one_wrap_out(); the session may end
  // either way (exit 0 or 1), not as bad input.
  void run_one_wrap(const std::string& scenario_text) {
    const fs::path scenario = dir_ / "scenario.yaml";
    std::ofstream(scenario) << scenario_text;
    const auto r = testing::run_cli("sim --quiet --max-wraps 1 --scenario " + scenario.string() +
                                    " --out " + one_wrap_out().string());
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  }
  fs::path one_wrap_out() const { return dir_ / "one_wrap"; }
};

TEST_F(SessionCli, ASessionWritesTheResultKeysTheReportAndEveryWrapsFrames) {
  const fs::path out = dir_ / "s";
  const auto r = testing::run_cli("sim --quiet --scenario " + paper("rod1_rope1") +
                                  " --max-wraps 2 --out " + out.string());
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  const auto j = read_json(out / "result.json");
  for (const char* k : {"scenario",
                        "seed",
                        "converged",
                        "wraps_to_converge",
                        "stop_reason",
                        "rod_estimate",
                        "rope_estimate",
                        "wraps",
                        "truth",
                        "timing_ms"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["scenario"], "rod1_rope1");
  EXPECT_NEAR(j["rod_estimate"]["radius_mm"].get<double>(), 21.0, 0.5);
  EXPECT_NEAR(j["rope_estimate"]["diameter_mm"].get<double>(), 7.0, 1.0);
  EXPECT_EQ(j["truth"]["rod_length_mm"].get<double>(), 120.0);
  ASSERT_GE(j["wraps"].size(), 1u);
  const auto& w = j["wraps"][0];
  for (const char* k : {"index",
                        "advance_mm",
                        "R_mm",
                        "Lprime_mm",
                        "height_px",
                        "q_a",
                        "measured",
                        "truth",
                        "execution_s"}) {
    EXPECT_TRUE(w.contains(k)) << k;
  }
  EXPECT_EQ(w["advance_mm"].get<double>(), 20.0);        // a0
  EXPECT_LE(w["R_mm"].get<double>(), 1.5 * 21.0 + 0.5);  // R0 = 1.5 r at most
  for (const char* k : {"gap_mm", "sag_mm", "pitch_mm", "winding_deg", "crossed"})
    EXPECT_TRUE(w["truth"].contains(k)) << k;
  // the first wrap really wrapped: one more turn on the rod than the drape's half turn
  EXPECT_GT(w["truth"]["winding_deg"].get<double>(), 500.0);
  for (const char* k : {"rod_estimation",
                        "rope_estimation",
                        "grasp_selection",
                        "motion_generation",
                        "feedback",
                        "sim_wall_per_wrap",
                        "execution_per_wrap"}) {
    EXPECT_GT(j["timing_ms"][k].get<double>(), 0.0) << k;
  }
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "initial" / "color.png"));
  EXPECT_TRUE(fs::exists(out / "wrap_01" / "color.png"));
  EXPECT_TRUE(fs::exists(out / "wrap_01" / "debug" / "wrap_overlay.png"));
  EXPECT_TRUE(fs::exists(out / "session.log"));
}

//! `scenario` run for 2 wraps straight through, and killed after its first wrap and resumed:
//! the same result.json but for the wall-clock timings.
void expect_resume_gives_the_same_result(const fs::path& dir, const std::string& scenario) {
  const fs::path through = dir / "through", killed = dir / "killed";
  const std::string common = "sim --quiet --scenario " + scenario + " --max-wraps 2 --out ";
  const auto a = testing::run_cli(common + through.string());
  ASSERT_TRUE(a.code == 0 || a.code == 1) << a.output;
  const auto k = testing::run_cli(common + killed.string() + " --kill-after-wraps 1");
  ASSERT_EQ(k.code, 137) << k.output;
  EXPECT_EQ(read_json(killed / "session.json")["wraps"].size(), 1u);
  const auto b = testing::run_cli("sim --quiet --resume " + killed.string() + " --max-wraps 2");
  ASSERT_EQ(b.code, a.code) << b.output;
  auto ja = read_json(through / "result.json"), jb = read_json(killed / "result.json");
  ja.erase("timing_ms");  // wall-clock measurements
  jb.erase("timing_ms");
  expect_same(ja, jb, "result");
}

//! A paper scenario's text with the fixed section held by the session's right arm.
std::string with_right_arm_hold(const std::string& name) {
  std::string text = file_text(paper(name));
  const std::string rope = "prewraps: 0}";
  const auto at = text.find(rope);
  if (at != std::string::npos) text.replace(at, rope.size(), "prewraps: 0, hold: right_arm}");
  return text;
}

//! A scenario's text with its empty `controller: {}` map given these overrides (unchanged
//! when it has none).
std::string with_controller(std::string text, const std::string& overrides) {
  const std::string none = "controller: {}";
  const auto at = text.find(none);
  if (at != std::string::npos) text.replace(at, none.size(), "controller: {" + overrides + "}");
  return text;
}

TEST_F(SessionCli, AKilledSessionResumesToTheSameResult) {
  ASSERT_NO_FATAL_FAILURE(expect_resume_gives_the_same_result(dir_, paper("rod2_rope1")));
}

// the resumed session plans the right arm's hold again from the first frame, and does not run it
TEST_F(SessionCli, AKilledSessionWhoseRightArmHoldsTheSectionResumesToTheSameResult) {
  const fs::path scenario = dir_ / "scenario.yaml";
  std::ofstream(scenario) << with_right_arm_hold("rod1_rope1");
  ASSERT_NO_FATAL_FAILURE(expect_resume_gives_the_same_result(dir_, scenario.string()));
  const std::string log = file_text((dir_ / "killed" / "session.log").string());
  EXPECT_NE(log.find("held since the start of the session"), std::string::npos) << log;
}

TEST_F(SessionCli, ACorruptSessionFileIsRefusedAndLeftAsItWas) {
  const fs::path out = dir_ / "c";
  fs::create_directories(out);
  std::ofstream(out / "scenario.yaml") << std::ifstream(paper("rod1_rope1")).rdbuf();
  std::ofstream(out / "seed.txt") << "1\n";
  std::ofstream(out / "session.json") << "{\"scenario\": \"rod1_rope1\", \"wraps\": [";
  const auto r = testing::run_cli("sim --quiet --resume " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("parse_error: session file"), std::string::npos) << r.output;
  std::ifstream in(out / "session.json");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}),
            "{\"scenario\": \"rod1_rope1\", \"wraps\": [");
}

// `hold: right_arm`: the session's right arm takes the fixed section 40 mm below the rod and
// 30 mm along it before the first wrap. The section then hangs behind the rod beside the active one
// in the image: the rope's width is read below its end (it read 8.8 mm, truth 7.0, across both),
// and wrap quality leaves it out of the last wrap (its valley read h 26.6 mm, truth 3.6).
TEST_F(SessionCli, TheRightArmHoldsTheFixedSectionAndItIsNotTakenForTheLastWrap) {
  const std::string text = with_right_arm_hold("rod1_rope1");
  ASSERT_NE(text.find("hold: right_arm"), std::string::npos);
  ASSERT_NO_FATAL_FAILURE(run_one_wrap(text));
  const fs::path out = one_wrap_out();
  const std::string log = file_text((out / "session.log").string());
  EXPECT_NE(log.find("right arm: holds the fixed section"), std::string::npos) << log;
  const auto j = read_json(out / "result.json");
  EXPECT_NEAR(j["rope_estimate"]["diameter_mm"].get<double>(), 7.0, 0.5);
  ASSERT_EQ(j["wraps"].size(), 1u) << j["stop_reason"];
  const auto& w = j["wraps"][0];
  EXPECT_GT(w["truth"]["winding_deg"].get<double>(), 500.0);
  EXPECT_NEAR(w["measured"]["sag_mm"].get<double>(), w["truth"]["sag_mm"].get<double>(), 0.5 * 7.0)
      << w.dump();
}

// The hold's place is the controller's (hold_below_rod_mm, hold_along_rod_mm): a scenario's
// override reaches the simulator's drape and the right arm's plan alike, or the gripper would
// close beside the section's end and the session stop `rope_lost` before its wrap.
TEST_F(SessionCli, TheRightArmHoldsTheSectionWhereTheControllerConfigPutsIt) {
  const std::string text = with_controller(with_right_arm_hold("rod1_rope1"),
                                           "hold_below_rod_mm: 60, hold_along_rod_mm: 10");
  ASSERT_NE(text.find("hold_along_rod_mm: 10"), std::string::npos);
  ASSERT_NO_FATAL_FAILURE(run_one_wrap(text));
  const fs::path out = one_wrap_out();
  const std::string log = file_text((out / "session.log").string());
  EXPECT_NE(log.find("60 mm below the rod and 10 mm along it"), std::string::npos) << log;
  const auto j = read_json(out / "result.json");
  ASSERT_EQ(j["wraps"].size(), 1u) << j["stop_reason"];
  EXPECT_GT(j["wraps"][0]["truth"]["winding_deg"].get<double>(), 500.0);
}

// An advance whose spiral the arm cannot lay (at a = -40 mm the left wrist meets the rod at the
// spiral's end for every R and L') is moved toward 0 until it can be, and the wrap records the a
// it laid; it stopped the session `unreachable` before (a hold-mode session was driven to -30 mm).
TEST_F(SessionCli, AnAdvanceTheArmCannotLayMovesTowardZeroUntilItCan) {
  const std::string text =
      with_controller(file_text(paper("rod1_rope3")), "a0_mm: -40, a_min_mm: -45");
  ASSERT_NE(text.find("a0_mm: -40"), std::string::npos);
  ASSERT_NO_FATAL_FAILURE(run_one_wrap(text));
  const fs::path out = one_wrap_out();
  const auto j = read_json(out / "result.json");
  ASSERT_EQ(j["wraps"].size(), 1u) << j["stop_reason"];
  const double a = j["wraps"][0]["advance_mm"].get<double>();
  EXPECT_GT(a, -40.0 + 1e-6);
  EXPECT_NEAR(a / 5.0, std::round(a / 5.0), 1e-6) << a;  // whole steps of a_unreachable_step_mm
  const std::string log = file_text((out / "session.log").string());
  EXPECT_NE(log.find("no spiral at a -40 mm: a -35 mm"), std::string::npos) << log;
}

// The paracord on the 17 mm rod started at a = -25 mm: its first turn lies ~60 mm on the fixed
// section's side of the earlier ones, where the section then hangs and the next spiral would
// start; the session takes it off before the next wrap. (From a0 = 20 mm it converges in 2
// wraps since a sprung turn sends R to the rod's radius, no turn going back on the way.)
TEST_F(SessionCli, ATurnThatWentBackIsUnwrappedBeforeTheNextWrap) {
  const fs::path scenario = dir_ / "scenario.yaml";
  std::ofstream(scenario) << with_controller(file_text(paper("rod2_rope3")), "a0_mm: -25");
  const fs::path out = dir_ / "p";
  const auto r = testing::run_cli("sim --quiet --scenario " + scenario.string() +
                                  " --max-wraps 2 --out " + out.string());
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  const auto wraps = read_json(out / "session.json")["wraps"];
  std::size_t back = 0;
  while (back + 1 < wraps.size() && !wraps[back]["went_back"].get<bool>()) ++back;
  ASSERT_LT(back + 1, wraps.size()) << "no turn went back before the last wrap: " << wraps.dump();
  EXPECT_TRUE(wraps[back + 1]["unwrapped_before"].get<bool>());
  const std::string log = file_text((out / "session.log").string());
  EXPECT_NE(log.find("the last turn went back over earlier ones -> unwrapping the rope"),
            std::string::npos)
      << log;
  EXPECT_TRUE(fs::exists(out / ("wrap_0" + std::to_string(back + 2) + "_unwrapped") / "color.png"));
}

// Issue 5's acceptance on scenes the controller must handle: a paper scenario and generated
// variants nobody tuned on (other rod radius, yaw, colours, camera pose). Converged within 5
// wraps, and at convergence the simulator's truth: the gap the camera faces and the gap averaged
// over the last turn <= 0.5 d (variant_1_0 had learnt a steady 0.35 q_a, 1.1 d open on average,
// while a steady gap counted as learnt up to a rope's width), the sag <= 1.5 d, no crossing.
// (The paracord on Rod1: below.)
struct ConvergenceCase {
  std::string label;
  std::string scenario_yaml;  // a paper file's text or a generated variant
};

void PrintTo(const ConvergenceCase& c, std::ostream* os) { *os << c.label; }

class SessionConvergence : public testing::TempDirTest,
                           public ::testing::WithParamInterface<ConvergenceCase> {};

TEST_P(SessionConvergence, ConvergesWithinFiveWrapsToATightWrap) {
  const fs::path scenario = dir_ / "scenario.yaml", out = dir_ / "s";
  std::ofstream(scenario) << GetParam().scenario_yaml;
  const auto r = testing::run_cli("sim --quiet --max-wraps 5 --scenario " + scenario.string() +
                                  " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(out / "result.json");
  ASSERT_TRUE(j["converged"].get<bool>()) << j["stop_reason"];
  EXPECT_LE(j["wraps_to_converge"].get<int>(), 5);
  const double d_mm = j["truth"]["rope_diameter_mm"].get<double>();
  const auto& last = j["wraps"].back()["truth"];
  EXPECT_LE(last["gap_at_front_mm"].get<double>(), 0.5 * d_mm) << last.dump();
  EXPECT_LE(std::abs(last["gap_mm"].get<double>()), 0.5 * d_mm) << last.dump();
  EXPECT_LE(last["sag_mm"].get<double>(), 1.5 * d_mm) << last.dump();
  EXPECT_FALSE(last["crossed"].get<bool>()) << last.dump();
}

INSTANTIATE_TEST_SUITE_P(
    Scenes,
    SessionConvergence,
    ::testing::Values(ConvergenceCase{"rod1_rope1", file_text(paper("rod1_rope1"))},
                      ConvergenceCase{"variant_1_0_yarn_light", variant_scenario_yaml(1, 0)},
                      ConvergenceCase{"variant_1_1_yarn_heavy", variant_scenario_yaml(1, 1)},
                      ConvergenceCase{"variant_1_3_yarn_light", variant_scenario_yaml(1, 3)},
                      ConvergenceCase{"variant_1_2_paracord", variant_scenario_yaml(1, 2)},
                      // another generator seed: a chenille hanging to the table outnumbers the
                      // thin rod's pixels (the rod estimate took the rope for a 4.9 mm rod)
                      ConvergenceCase{"variant_2_1_yarn_heavy", variant_scenario_yaml(2, 1)},
                      ConvergenceCase{"rod2_rope3", file_text(paper("rod2_rope3"))}),
    [](const auto& info) { return info.param.label; });

// The paper's Table III: the stiff cord converged at a negative advance (Rod1: paracord -21.0 mm
// in 5 wraps, light yarn -2.7 mm). Here: the paracord on Rod1 within the paper's 5 wraps (2:
// its first turn springs 46 mm off the first feasible R, 26.5 mm; the sprung-turn rule sends R
// to the rod's radius and the turn is unwrapped before the second), tight by the simulator's
// truth, at a negative advance. Whether that lies below the light yarn's depends on the CPU (the
// yarn laid 5.2 mm on the machines before 2026-12-21, -6.6 mm on that day's: docs/control.md), so
// it is not asserted.
TEST_F(SessionCli, TheParacordOnRod1ConvergesTightAtANegativeAdvanceWithinFiveWraps) {
  const fs::path out = dir_ / "p";
  const auto r =
      testing::run_cli("sim --quiet --scenario " + paper("rod1_rope3") + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(out / "result.json");
  ASSERT_TRUE(j["converged"].get<bool>()) << j["stop_reason"];
  EXPECT_LE(j["wraps_to_converge"].get<int>(), 5);
  const double d_mm = j["truth"]["rope_diameter_mm"].get<double>();
  const auto& last = j["wraps"].back();
  EXPECT_LT(last["advance_mm"].get<double>(), 0.0);
  EXPECT_LE(last["truth"]["gap_at_front_mm"].get<double>(), 0.5 * d_mm) << last.dump();
  EXPECT_LE(std::abs(last["truth"]["gap_mm"].get<double>()), 0.5 * d_mm) << last.dump();
  EXPECT_LE(last["truth"]["sag_mm"].get<double>(), 1.5 * d_mm) << last.dump();
  EXPECT_FALSE(last["truth"]["crossed"].get<bool>()) << last.dump();
  // a turn that sprang is taken off before the next wrap, which would start from its loose coil
  const auto wraps = read_json(out / "session.json")["wraps"];
  ASSERT_GE(wraps.size(), 2u);
  EXPECT_TRUE(wraps[0]["sprung"].get<bool>()) << wraps[0].dump();
  EXPECT_TRUE(wraps[1]["unwrapped_before"].get<bool>()) << wraps[1].dump();
  const std::string log = file_text((out / "session.log").string());
  EXPECT_NE(log.find("the last turn sprang off its helix -> unwrapping the rope"),
            std::string::npos)
      << log;
}

// The paper's experiment cut to one wrap a session: the six scenes, each into its folder, then
// Tables III and II and the acceptance measures, which must say what the sessions' files say.
TEST_F(SessionCli, TheExperimentRunsTheSixPaperScenesAndWritesTheTablesAndTheAcceptanceMeasures) {
  const fs::path out = dir_ / "experiment";
  const auto r = testing::run_cli("experiment --max-wraps 1 --out " + out.string());
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.output;
  const std::vector<std::string> names{
      "rod1_rope1", "rod1_rope2", "rod1_rope3", "rod2_rope1", "rod2_rope2", "rod2_rope3"};
  int converged = 0, wraps = 0, agreeing = 0;
  std::map<std::string, double> learnt;  // the converged sessions' a [mm]
  for (const auto& n : names) {
    const auto j = read_json(out / n / "result.json");
    EXPECT_EQ(j["scenario"], n);
    ASSERT_EQ(j["wraps"].size(), 1u) << n << ": " << j["stop_reason"];
    converged += j["converged"].get<bool>() ? 1 : 0;
    if (j["converged"].get<bool>()) learnt[n] = j["wraps"].back()["advance_mm"].get<double>();
    const double d = j["truth"]["rope_diameter_mm"].get<double>();
    for (const auto& w : j["wraps"]) {
      ++wraps;
      const bool gap = std::abs(w["measured"]["gap_mm"].get<double>() -
                                w["truth"]["gap_at_front_mm"].get<double>()) <= 0.5 * d;
      const bool sag = std::abs(w["measured"]["sag_mm"].get<double>() -
                                w["truth"]["sag_mm"].get<double>()) <= 0.5 * d;
      agreeing += gap && sag ? 1 : 0;
    }
  }
  EXPECT_EQ(r.code, converged == 6 ? 0 : 1);
  const auto tables = read_json(out / "tables.json");
  ASSERT_EQ(tables.size(), 6u);
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(tables[i]["scenario"], names[i]);
    EXPECT_EQ(tables[i]["advance_mm"][0].get<double>(), 20.0);  // a0
  }
  const std::string md = file_text((out / "tables.md").string());
  EXPECT_NE(md.find("## Table III equivalent"), std::string::npos) << md;
  EXPECT_NE(md.find("## Table II equivalent"), std::string::npos) << md;
  EXPECT_NE(md.find("| sessions converged (both stop rules) | all | " + std::to_string(converged) +
                    " of 6 |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| 90 % of wraps | " + std::to_string(agreeing) + " of " + std::to_string(wraps)),
      std::string::npos)
      << md;
  // on each rod the stiffest rope that converged (Rope3, the paracord, then Rope2, the chenille)
  // against the others that converged
  int compared = 0, ordered = 0;
  for (const std::string rod : {"rod1", "rod2"}) {
    std::vector<double> a;  // the converged sessions' a, Rope1 to Rope3
    for (const std::string rope : {"_rope1", "_rope2", "_rope3"}) {
      if (learnt.count(rod + rope)) a.push_back(learnt[rod + rope]);
    }
    if (a.size() < 2) continue;
    ++compared;
    ordered += a.back() < *std::min_element(a.begin(), a.end() - 1) ? 1 : 0;
  }
  EXPECT_NE(md.find("| every rod | " + std::to_string(ordered) + " of " + std::to_string(compared) +
                    " rods |"),
            std::string::npos)
      << md;
}

TEST_F(SessionCli, SimWithoutAScenarioIsBadInput) {
  const auto r = testing::run_cli("sim --out " + (dir_ / "x").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--scenario and --out"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

}  // namespace
}  // namespace ropewrap
