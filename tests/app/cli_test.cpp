// The ropewrap CLI as a user runs it: exit codes, messages, and nothing half-written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/data_paths.hpp"
#include "core/rgbd_frame.hpp"
#include "testing/cli_run.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap {
namespace {
namespace fs = std::filesystem;

using testing::CliRun;
CliRun run(const std::string& args) { return testing::run_cli(args); }

class Cli : public testing::TempDirTest {
 protected:
  fs::path write_scenario(const std::string& rope_line,
                          const std::string& rod_center = "[0.45, 0.02, 0.40]",
                          const std::string& size = "") {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << "name: cli\nrod: {radius_mm: 21, length_mm: 280, center_m: " << rod_center
                     << "}\n"
                     << rope_line << "\ncamera: {" << size
                     << "position_m: [1.05, 0.02, 0.48], look_at_m: [0.45, 0.02, 0.40]}\n";
    return p;
  }
  // a 120 mm rod whose +y end lies beyond the wrap, so that the wrist clears it
  fs::path write_clear_rod_scenario(const std::string& rope_line) {
    const fs::path p = write_scenario(rope_line, "[0.45, -0.04, 0.40]");
    std::string yaml;
    {
      std::ifstream in(p);
      yaml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    yaml.replace(yaml.find("length_mm: 280"), 14, "length_mm: 120");
    std::ofstream(p) << yaml;
    return p;
  }
  // The scenario's controller map reaches the left arm's plan as it reaches the session: on the
  // clear rod, where only L' = 60 mm plans (the planner's own range laid it), `command` (the
  // scenario and `--out DIR` appended) with an L' range up to 55 mm plans nothing, trying
  // `first_candidate`, and writes no DIR.
  void expect_only_the_scenarios_lprime_range_searched(const std::string& command,
                                                       const std::string& first_candidate) {
    const auto s =
        write_clear_rod_scenario("rope: {preset: yarn_light}\ncontroller: {Lprime_max_mm: 55}");
    const fs::path out = dir_ / "out";
    const CliRun r = run(command + " --scenario " + s.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(first_candidate), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("L' 60 mm"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
};

TEST_F(Cli, UnknownPresetExitsWithBadInputAndWritesNothing) {
  const auto s = write_scenario("rope: {preset: nylon}");
  const CliRun r = run("sim-frame --scenario " + s.string() + " --out " + (dir_ / "f").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("rope.preset: unknown value 'nylon'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "f"));
}

TEST_F(Cli, UnreachableRodExitsWithBadInput) {
  const auto s = write_scenario("rope: {preset: paracord}", "[0.9, 0.02, 0.40]");
  const CliRun r = run("sim-wrap --scenario " + s.string() + " --out " + (dir_ / "w").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unreachable"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "w"));
}

TEST_F(Cli, NegativeSpiralRadiusExitsWithBadInput) {
  const auto s = write_scenario("rope: {preset: paracord}");
  const CliRun r =
      run("sim-wrap --scenario " + s.string() + " --radius-mm -5 --out " + (dir_ / "w").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--radius-mm -5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "w"));
}

TEST_F(Cli, MissingScenarioFileIsNamed) {
  const CliRun r = run("sim-frame --scenario " + (dir_ / "none.yaml").string() + " --out " +
                       (dir_ / "f").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("none.yaml' cannot be opened"), std::string::npos) << r.output;
}

TEST_F(Cli, SimFrameWritesALoadableFrameWithTruth) {
  const auto s = write_scenario("rope: {preset: yarn_light}");
  const CliRun r =
      run("sim-frame --scenario " + s.string() + " --seed 4 --out " + (dir_ / "f").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "f" / "truth.json"));
  const auto f = load_frame(dir_ / "f");
  ASSERT_TRUE(f.ok()) << f.error().brief();
  EXPECT_EQ(f->intrinsics.width, 1280);
  EXPECT_GT(cv::countNonZero(f->depth), 1280 * 720 / 2);
  EXPECT_TRUE(f->T_world_camera.has_value());
}

TEST_F(Cli, SimFrameRendersTheVgaMode) {
  const auto s =
      write_scenario("rope: {preset: paracord}", "[0.45, 0.02, 0.40]", "width: 640, height: 480, ");
  const CliRun r = run("sim-frame --scenario " + s.string() + " --out " + (dir_ / "f").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto f = load_frame(dir_ / "f");
  ASSERT_TRUE(f.ok()) << f.error().brief();
  EXPECT_EQ(f->color.cols, 640);
  EXPECT_EQ(f->depth.rows, 480);
  EXPECT_NEAR(f->intrinsics.fx, 613.3, 0.05);
  // the rod centre sits near the image centre, at the distance the scenario puts it
  const double z = f->depth_m(320, 240 + 8);
  EXPECT_NEAR(z, 0.6 - 0.021, 0.01);
}

TEST_F(Cli, PerceiveOnASimulatedFramePrintsTheEstimatesAndWritesOverlays) {
  const auto s = write_scenario("rope: {preset: yarn_light}");
  ASSERT_EQ(run("sim-frame --scenario " + s.string() + " --out " + (dir_ / "f").string()).code, 0);
  const CliRun r = run("perceive --frame " + (dir_ / "f").string() + " --stage all --debug " +
                       (dir_ / "dbg").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["rod_estimate"]["radius_mm"].get<double>(), 21.0, 0.5);
  EXPECT_NEAR(j["rod_estimate"]["length_mm"].get<double>(), 280.0, 5.0);
  EXPECT_EQ(j["rod_estimate"]["center_m"].size(), 3u);
  EXPECT_EQ(j["rod_estimate"]["axis"].size(), 3u);
  EXPECT_NEAR(j["rope_estimate"]["diameter_mm"].get<double>(), 7.0, 1.0);
  EXPECT_GT(j["rope_estimate"]["diameter_px"].get<double>(), 5.0);
  EXPECT_EQ(j["rope_estimate"]["hue_range"].size(), 2u);
  EXPECT_EQ(j["grasp"]["active"]["point_m"].size(), 3u);
  // the unwrapped drape has no wrap to check: said in the JSON, not fatal for --stage all
  EXPECT_FALSE(j.contains("wrap_quality"));
  EXPECT_NE(j["wrap_quality_error"].get<std::string>().find("laid no turn"), std::string::npos);
  EXPECT_EQ(j["camera"]["source"], "marker+depth");
  for (const char* png :
       {"rod_overlay.png", "rope_overlay.png", "grasp_overlay.png", "wrap_overlay.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "dbg" / png)) << png;
  }
}

TEST_F(Cli, PerceiveLeavesTheClampsSectionOutOfTheHeightWhenToldWhereTheClampIs) {
  // paracord on Rod1 after one scripted wrap: the clamp's section shows under the rod, 13 mm
  // down, beside the turn's valley
  const std::string scenario = data_path("scenarios/paper/rod1_rope3.yaml").string();
  ASSERT_EQ(run("sim-wrap --scenario " + scenario + " --out " + (dir_ / "w").string()).code, 0);
  const std::string frames = "perceive --frame " + (dir_ / "w" / "after").string() +
                             " --reference " + (dir_ / "w" / "before").string() + " --stage wrap";
  const CliRun clamped = run(frames + " --clamp-below-rod-mm 13");
  const CliRun unknown = run(frames);
  ASSERT_EQ(clamped.code, 0) << clamped.output;
  ASSERT_EQ(unknown.code, 0) << unknown.output;
  std::ifstream in(dir_ / "w" / "truth.json");
  const double sag_mm = nlohmann::json::parse(in)["wrap"]["sag_mm"].get<double>();
  const auto c = nlohmann::json::parse(clamped.output), u = nlohmann::json::parse(unknown.output);
  const double d_mm = 3.2;
  EXPECT_NEAR(c["wrap_quality"]["height_mm"].get<double>(), sag_mm, 0.5 * d_mm);
  EXPECT_GT(u["wrap_quality"]["height_mm"].get<double>(), sag_mm + d_mm);  // the section's end
  EXPECT_EQ(c["clamped_section"]["below_rod_mm"].get<double>(), 13.0);
  EXPECT_FALSE(u.contains("clamped_section"));
}

TEST_F(Cli, PerceiveRejectsACameraYamlWithNaNAsBadInput) {
  const auto s = write_scenario("rope: {preset: paracord}");
  ASSERT_EQ(run("sim-frame --scenario " + s.string() + " --out " + (dir_ / "f").string()).code, 0);
  std::ifstream in(dir_ / "f" / "camera.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  yaml.replace(yaml.find("fx: 920"), 7, "fx: .nan");
  std::ofstream(dir_ / "f" / "camera.yaml") << yaml;
  const CliRun r = run("perceive --frame " + (dir_ / "f").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("parse_error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fx"), std::string::npos) << r.output;
}

TEST_F(Cli, PlanWritesTheLeftArmTrajectoryAndAPlotForAFeasibleRod) {
  const auto s = write_clear_rod_scenario("rope: {preset: yarn_light}");
  const CliRun r =
      run("plan --scenario " + s.string() + " --start-y-mm 30 --out " + (dir_ / "p").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir_ / "p" / "left_arm.json");
  const auto j = nlohmann::json::parse(in);
  const std::vector<std::string> order{"yumi_joint_1_l",
                                       "yumi_joint_2_l",
                                       "yumi_joint_7_l",
                                       "yumi_joint_3_l",
                                       "yumi_joint_4_l",
                                       "yumi_joint_5_l",
                                       "yumi_joint_6_l"};
  EXPECT_EQ(j["joint_names"].get<std::vector<std::string>>(), order);
  ASSERT_EQ(j["segments"].size(), 8u);
  EXPECT_EQ(j["segments"][3]["name"], "spiral");
  // the right arm holds the fixed section: approach, then the pick it closes after
  std::ifstream rin(dir_ / "p" / "right_arm.json");
  const auto rj = nlohmann::json::parse(rin);
  EXPECT_EQ(rj["joint_names"][0], "yumi_joint_1_r");
  ASSERT_EQ(rj["segments"].size(), 2u);
  EXPECT_EQ(rj["segments"][1]["gripper_after"], "close");
  // where the session's would hold (config/default.yaml): 40 mm below the 21 mm rod, 30 mm along
  // it from the section, which the drape lays half a turn (prewraps 0) before B (y 30 mm)
  const auto grasp = rj["grasp_point_m"].get<std::vector<double>>();
  EXPECT_NEAR(grasp[2], 0.40 - 0.021 - 0.040, 1e-4);
  EXPECT_NEAR(grasp[1], -0.04 + 0.030 - 0.5 * 0.007 - 0.030, 1e-4);
  EXPECT_EQ(j["segments"][1]["gripper_after"], "close");
  EXPECT_EQ(j["segments"][4]["gripper_after"], "open");
  const auto& spiral = j["segments"][3]["points"];
  ASSERT_GT(spiral.size(), 100u);
  EXPECT_EQ(spiral[0]["time_s"].get<double>(), 0.0);
  for (double v : spiral[0]["velocities"].get<std::vector<double>>()) EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(fs::exists(dir_ / "p" / "gripper_path.png"));
}

TEST_F(Cli, PlanSearchesOnlyTheScenariosLPrimeRange) {
  expect_only_the_scenarios_lprime_range_searched("plan --start-y-mm 30", "R 31.5 mm, L' 55 mm");
}

TEST_F(Cli, SimWrapWithTheArmSearchesOnlyTheScenariosLPrimeRange) {
  expect_only_the_scenarios_lprime_range_searched("sim-wrap --arm", "R 21 mm, L' 55 mm");
}

TEST_F(Cli, PlanForTheRodTheArmCannotClearSaysWhyAndWritesNothing) {
  const auto s = write_scenario("rope: {preset: yarn_light}");
  const CliRun r = run("plan --scenario " + s.string() + " --out " + (dir_ / "p").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no feasible spiral"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("touches rod"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "p"));
}

TEST_F(Cli, PerceiveOnAMissingFolderExitsWithBadInput) {
  const CliRun r = run("perceive --frame " + (dir_ / "nothing").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("file_not_found"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ropewrap
