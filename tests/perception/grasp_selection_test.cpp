// Grasp point selection on simulated frames (issue: the point within 5 mm, in 3-D, of the true
// rope centreline point at l_gp), and the segmenter's model loading path.

#include "perception/grasp_selection.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/units.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "perception/sim_frames.hpp"
#include "testing/temp_dir.hpp"

namespace ropewrap::perception {
namespace {

class GraspAccuracy : public testing::PaperDrapeTest {};

TEST_P(GraspAccuracy, ActivePointWithinFiveMillimetresOfTheTrueRopeAtLgp) {
  const Scenario& sc = sc_;
  const RgbdFrame& f = drape_.frame;
  const RodEstimate& rod = rod_;
  const RopeEstimate& rope = rope_;
  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  // the camera sees about 0.3 m below the rod: 310 mm is extrapolated past the image's bottom
  for (double l : {0.05, 0.15, 0.25, 0.31}) {
    GraspRequest request;
    request.l_gp_active_m = l;
    auto g = select_grasp(f, rod, rope, request, GraspSelectionConfig{}, segmenter);
    ASSERT_TRUE(g.ok()) << g.error().brief();
    const Eigen::Vector3d truth = testing::true_point_below_rod(drape_.world->rope_centreline(), sc.rod, l);
    EXPECT_LT((g->active.point_world - truth).norm(), 0.005)
        << "l_gp " << m_to_mm(l) << " mm: " << g->active.point_world.transpose() << " vs " << truth.transpose()
        << (g->active.extrapolated ? " (extrapolated)" : "");
    const Eigen::Vector2d truth_px = f.intrinsics.project(f.T_world_camera->inverse() * truth);
    EXPECT_EQ(g->active.extrapolated, truth_px.y() > f.intrinsics.height - 10) << m_to_mm(l);
    // the fixed section hangs behind the rod in this setup, and the result says so
    EXPECT_FALSE(g->fixed.has_value());
    EXPECT_FALSE(g->fixed_note.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, GraspAccuracy, ::testing::Values("rod1_rope1", "rod1_rope2", "rod2_rope3"));

TEST(GraspSelection, NoRopeBelowTheRodIsNotVisible) {
  const Scenario sc = testing::paper_scenario("rod1_rope1");
  auto drape = testing::drape_frame(sc, 1);
  ASSERT_TRUE(drape.world);
  RgbdFrame f = drape.frame;
  const auto estimates = testing::rod_and_rope(f);
  ASSERT_TRUE(estimates);
  const auto& [rod, rope] = *estimates;
  // grey out everything below the rod: no section hangs there
  const int below = static_cast<int>(std::max(rod.outline_px[2].y, rod.outline_px[3].y)) + 2;
  f.color(cv::Range(below, f.color.rows), cv::Range::all()).setTo(cv::Scalar(128, 128, 128));
  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  auto g = select_grasp(f, rod, rope, GraspRequest{}, GraspSelectionConfig{}, segmenter);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().code, ErrorCode::kNotVisible);
  EXPECT_NE(g.error().message.find("no rope line"), std::string::npos) << g.error().brief();
}

class OnnxLoading : public testing::TempDirTest {};

TEST_F(OnnxLoading, MissingModelSaysNoModel) {
  auto s = OnnxSegmenter::load(dir_ / "absent.onnx");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kFileNotFound);
  EXPECT_NE(s.error().message.find("no model"), std::string::npos) << s.error().brief();
}

TEST_F(OnnxLoading, FileThatIsNotOnnxIsAParseError) {
  std::ofstream(dir_ / "bad.onnx") << "this is not a protobuf";
  auto s = OnnxSegmenter::load(dir_ / "bad.onnx");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kParseError) << s.error().brief();
}

}  // namespace
}  // namespace ropewrap::perception
