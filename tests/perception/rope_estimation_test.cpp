// Rope estimation on simulated frames of the three presets (issue: diameter within 1 mm; the
// hue range holds >= 95 % of the rope's pixels and <= 1 % of the rod's, both through the chroma
// gate perception applies to every hue).

#include "perception/rope_estimation.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/units.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/sim_frames.hpp"

namespace ropewrap::perception {
namespace {

//! Fraction of the pixels of `mask` that the rope's hue threshold (with perception's chroma
//! gate: grey and dark pixels have no meaningful hue) classifies as rope.
double fraction_in_range(const cv::Mat& hsv, const cv::Mat& mask, const HueRange& range) {
  const int all = cv::countNonZero(mask);
  if (all == 0) return -1;
  const cv::Mat in = hue_range_mask(hsv, range, RopeEstimationConfig{}.gate, mask);
  return static_cast<double>(cv::countNonZero(in)) / all;
}

class RopeAccuracy : public testing::PaperDrapeTest {};

TEST_P(RopeAccuracy, DiameterWithinOneMillimetreAndHueRangeSeparatesRopeFromRod) {
  const Scenario& sc = sc_;
  const RgbdFrame& f = drape_.frame;
  const RopeEstimate& rope = rope_;
  const double d = sc.rope.properties.diameter_m;
  EXPECT_NEAR(rope.diameter_m, d, 0.001) << rope.diameter_source;

  cv::Mat hsv;
  cv::cvtColor(f.color, hsv, cv::COLOR_BGR2HSV);
  const cv::Mat rope_px =
      testing::true_rope_pixels(drape_.world->rope_centreline(), d, f, *f.T_world_camera);
  ASSERT_GT(cv::countNonZero(rope_px), 500);
  EXPECT_GE(fraction_in_range(hsv, rope_px, rope.hue), 0.95);
  // rod pixels: where the frame's depth is the true rod surface's, away from the rope
  cv::Mat rod_px = testing::true_rod_pixels(sc.rod, f, *f.T_world_camera);
  cv::Mat near_rope;
  cv::dilate(rope_px, near_rope, cv::getStructuringElement(cv::MORPH_ELLIPSE, {25, 25}));
  rod_px.setTo(0, near_rope);
  ASSERT_GT(cv::countNonZero(rod_px), 3000);
  EXPECT_LE(fraction_in_range(hsv, rod_px, rope.hue), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Presets,
                         RopeAccuracy,
                         ::testing::Values("rod1_rope1", "rod1_rope2", "rod2_rope3"));

TEST(RopeEstimation, RopeOfTheRodsColourIsReportedAsNoSecondColour) {
  Scenario sc = testing::paper_scenario("rod1_rope1");
  sc.rope.properties.color_rgb = sc.rod.color_rgb;
  // a rod long enough that the same-coloured hanging strand does not outgrow it in the rod mask
  // (on the 120 mm rod, rod estimation itself already refuses: the strand dominates the mask)
  sc.rod.length_m = 0.28;
  sc.rod.center_m.y() = 0.02;
  auto drape = testing::drape_frame(sc, 1);
  ASSERT_TRUE(drape.world);
  const RgbdFrame& f = drape.frame;
  auto rod = testing::estimate_rod_default(f);
  ASSERT_TRUE(rod.ok()) << rod.error().brief();
  auto rope = estimate_rope(f, rod.value(), RopeEstimationConfig{});
  ASSERT_FALSE(rope.ok());
  EXPECT_EQ(rope.error().code, ErrorCode::kNotVisible) << rope.error().brief();
  EXPECT_NE(rope.error().message.find("another colour than the rod"), std::string::npos)
      << rope.error().brief();
}

TEST(RopeEstimation, NoRopeOnTheRodIsNotVisible) {
  const Scenario sc = testing::paper_scenario("rod1_rope1");
  auto drape = testing::drape_frame(sc, 1);
  ASSERT_TRUE(drape.world);
  RgbdFrame f = drape.frame;
  auto rod = testing::estimate_rod_default(f);
  ASSERT_TRUE(rod.ok());
  // paint the rope's pixels with the rod's colour: a rod with no rope on it
  cv::Mat hsv;
  cv::cvtColor(f.color, hsv, cv::COLOR_BGR2HSV);
  cv::Mat red1, red2;
  cv::inRange(hsv, cv::Scalar(0, 40, 20), cv::Scalar(15, 255, 255), red1);
  cv::inRange(hsv, cv::Scalar(150, 40, 20), cv::Scalar(180, 255, 255), red2);
  f.color.setTo(cv::Scalar(200, 70, 40), red1 | red2);
  auto rope = estimate_rope(f, rod.value(), RopeEstimationConfig{});
  ASSERT_FALSE(rope.ok());
  EXPECT_EQ(rope.error().code, ErrorCode::kNotVisible);
  EXPECT_NE(rope.error().message.find("no rope on the rod"), std::string::npos)
      << rope.error().brief();
}

}  // namespace
}  // namespace ropewrap::perception
