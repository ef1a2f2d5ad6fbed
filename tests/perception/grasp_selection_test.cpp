// Grasp point selection on simulated frames (issue: the point within 5 mm, in 3-D, of the true
// rope centreline point at l_gp), and the segmenter's model loading path.

#include "perception/grasp_selection.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>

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
    const Eigen::Vector3d truth =
        testing::true_point_below_rod(drape_.world->rope_centreline(), sc.rod, l);
    EXPECT_LT((g->active.point_world - truth).norm(), 0.005)
        << "l_gp " << m_to_mm(l) << " mm: " << g->active.point_world.transpose() << " vs "
        << truth.transpose() << (g->active.extrapolated ? " (extrapolated)" : "");
    const Eigen::Vector2d truth_px = f.intrinsics.project(f.T_world_camera->inverse() * truth);
    EXPECT_EQ(g->active.extrapolated, truth_px.y() > f.intrinsics.height - 10) << m_to_mm(l);
    // the fixed section hangs behind the rod in this setup, and the result says so
    EXPECT_FALSE(g->fixed.has_value());
    EXPECT_FALSE(g->fixed_note.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Presets,
                         GraspAccuracy,
                         ::testing::Values("rod1_rope1", "rod1_rope2", "rod2_rope3"));

// The paracord's drape (rod1_rope3, noise seed 3) and its estimates, settled once for the tests
// that edit a copy of its frame.
class StiffCordDrape : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sc_ = testing::paper_scenario("rod1_rope3");
    drape_ = testing::estimated_drape(sc_, 3);
  }
  static void TearDownTestSuite() { drape_.reset(); }
  static inline Scenario sc_;
  static inline std::optional<testing::EstimatedDrape> drape_;
};

// A stiff cord's hanging section does not stay in the plane tangent to the rod: after a wrap the
// paracord hung ~30 mm toward the camera and a pick placed on that plane closed on nothing. Here
// the drape's hanging section is tilted 17 degrees toward the camera about the rod's lower edge:
// each true centreline point and each rope pixel (and its edge pixels) comes nearer along its
// camera ray by 0.3 x its height below the edge, capped at 45 mm (what a pendulum swing does to the
// depth).
TEST_F(StiffCordDrape, HangingSectionSwungTowardTheCameraIsPlacedFromDepth) {
  ASSERT_TRUE(drape_);
  const auto& [drape, rod, rope] = *drape_;
  RgbdFrame f = drape.frame;
  const Pose& T_wc = *f.T_world_camera;
  const Eigen::Vector3d o = T_wc.translation();
  const double edge_z = sc_.rod.center_m.z() - sc_.rod.radius_m;
  const auto nearer_m = [&](const Eigen::Vector3d& p) {
    return std::clamp(0.3 * (edge_z - p.z()), 0.0, 0.045);
  };
  const auto swung = [&](const Eigen::Vector3d& p) {
    const double z = (T_wc.inverse() * p).z();
    return Eigen::Vector3d(o + (1.0 - nearer_m(p) / z) * (p - o));
  };

  const std::vector<Eigen::Vector3d> centreline = drape.world->rope_centreline();
  // the true rope discs, grown to the mask's edge pixels (the background behind them is far)
  cv::Mat rope_px = testing::true_rope_pixels(centreline, sc_.rope.properties.diameter_m, f, T_wc);
  cv::dilate(rope_px, rope_px, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  for (int v = 0; v < f.depth.rows; ++v) {
    for (int u = 0; u < f.depth.cols; ++u) {
      const double z = f.depth_m(u, v);
      if (!rope_px.at<std::uint8_t>(v, u) || z <= 0) continue;
      const Eigen::Vector3d p = T_wc * f.intrinsics.unproject(u, v, z);
      f.depth.at<std::uint16_t>(v, u) =
          static_cast<std::uint16_t>(std::lround((z - nearer_m(p)) / f.depth_scale_m));
    }
  }
  std::vector<Eigen::Vector3d> swung_centreline;
  for (const auto& p : centreline) swung_centreline.push_back(swung(p));

  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  for (double l : {0.06, 0.15}) {  // the cord 18 and 45 mm nearer than the plane
    GraspRequest request;
    request.l_gp_active_m = l;
    auto g = select_grasp(f, rod, rope, request, GraspSelectionConfig{}, segmenter);
    ASSERT_TRUE(g.ok()) << g.error().brief();
    const Eigen::Vector3d truth = testing::true_point_below_rod(swung_centreline, sc_.rod, l);
    EXPECT_TRUE(g->active.from_depth) << m_to_mm(l);
    EXPECT_LT((g->active.point_world - truth).norm(), 0.005)
        << "l_gp " << m_to_mm(l) << " mm: " << g->active.point_world.transpose() << " vs "
        << truth.transpose();
  }
}

// The table's beige lies inside a red cord's loose hue range (hue 9-20, saturation 32-39): where
// a section ran slanted over it (a paracord's end bent onto the table), every column the cord
// crossed joined a block of table to the mask, the line wandered through it and the pick landed
// 17 mm off the cord (variant_1_2: the gripper closed on nothing). Here the hanging section
// bends onto a slant over a 90 x 90 px patch of that beige and ends there; the line stays on the
// cord.
TEST_F(StiffCordDrape, ALooseHueRegionWiderThanTheRopeDoesNotCarryTheLineOffIt) {
  ASSERT_TRUE(drape_);
  const auto& [drape, rod, rope] = *drape_;
  RgbdFrame f = drape.frame;
  const Eigen::Vector3d top =
      testing::true_point_below_rod(drape.world->rope_centreline(), sc_.rod, 0.10);
  const Eigen::Vector2d t = f.intrinsics.project(f.T_world_camera->inverse() * top);
  const cv::Point a(static_cast<int>(t.x()), static_cast<int>(t.y())), b = a + cv::Point(60, 80);
  const cv::Vec3b cord = f.color.at<cv::Vec3b>(a.y - 4, a.x);
  ASSERT_TRUE(cv::Rect(0, 0, f.color.cols, f.color.rows).contains(b + cv::Point(20, 10)));
  // the section ends on the slant: below the patch its pixels take the colour beside them
  for (int v = b.y + 10; v < f.color.rows; ++v) {
    for (int u = a.x - 15; u <= a.x + 15; ++u)
      f.color.at<cv::Vec3b>(v, u) = f.color.at<cv::Vec3b>(v, a.x - 25);
  }
  f.color(cv::Rect(a + cv::Point(-15, 0), b + cv::Point(15, 10)))
      .setTo(cv::Scalar(146, 152, 167));  // hsv (9, 32, 167)
  cv::line(f.color,
           a,
           b,
           cv::Scalar(cord[0], cord[1], cord[2]),
           std::max(3, static_cast<int>(rope.diameter_px)));

  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  auto sections = find_rope_sections(f, rod, rope, GraspSelectionConfig{}, segmenter);
  ASSERT_TRUE(sections.ok()) << sections.error().brief();
  const Eigen::Vector2d ab(b.x - a.x, b.y - a.y);
  int on_slant = 0;
  for (const cv::Point& p : sections->active_px) {
    if (p.y < a.y + 5 || p.y > b.y - 5) continue;
    const Eigen::Vector2d ap(p.x - a.x, p.y - a.y);
    const double off = std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / ab.norm();
    EXPECT_LE(off, 3.0) << "line pixel (" << p.x << ", " << p.y << ")";
    ++on_slant;
  }
  EXPECT_GT(on_slant, 60);  // the line follows the slant down, not only to its top
}

// The session finds the sections once per frame and asks for points at many l_gp (one per
// candidate L'): the points are select_grasp's, and a bad l_gp or line is named.
TEST(GraspSelection, PointsOnFoundSectionsAreSelectGraspsPoints) {
  const auto e = testing::estimated_drape(testing::paper_scenario("rod1_rope1"), 1);
  ASSERT_TRUE(e);
  const auto& [drape, rod, rope] = *e;
  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  const GraspSelectionConfig cfg;
  auto sections = find_rope_sections(drape.frame, rod, rope, cfg, segmenter);
  ASSERT_TRUE(sections.ok()) << sections.error().brief();
  for (double l : {0.08, 0.19}) {
    GraspRequest request;
    request.l_gp_active_m = l;
    auto g = select_grasp(drape.frame, rod, rope, request, cfg, segmenter);
    auto p = point_on_section(drape.frame, rod, rope, sections->active_px, l, cfg);
    ASSERT_TRUE(g.ok() && p.ok());
    EXPECT_LT((p->point_world - g->active.point_world).norm(), 1e-12) << m_to_mm(l);
  }
  auto too_far = point_on_section(drape.frame, rod, rope, sections->active_px, 2.5, cfg);
  ASSERT_FALSE(too_far.ok());
  EXPECT_EQ(too_far.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(too_far.error().message.find("2500"), std::string::npos) << too_far.error().brief();
  auto no_line = point_on_section(drape.frame, rod, rope, {}, 0.1, cfg);
  ASSERT_FALSE(no_line.ok());
  EXPECT_NE(no_line.error().message.find("0 px"), std::string::npos) << no_line.error().brief();
}

TEST(GraspSelection, NoRopeBelowTheRodIsNotVisible) {
  const auto e = testing::estimated_drape(testing::paper_scenario("rod1_rope1"), 1);
  ASSERT_TRUE(e);
  const auto& [drape, rod, rope] = *e;
  RgbdFrame f = drape.frame;
  // grey out everything below the rod: no section hangs there
  const int below = static_cast<int>(std::max(rod.outline_px[2].y, rod.outline_px[3].y)) + 2;
  f.color(cv::Range(below, f.color.rows), cv::Range::all()).setTo(cv::Scalar(128, 128, 128));
  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  auto g = select_grasp(f, rod, rope, GraspRequest{}, GraspSelectionConfig{}, segmenter);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().code, ErrorCode::kNotVisible);
  EXPECT_NE(g.error().message.find("no rope line"), std::string::npos) << g.error().brief();
}

// A rope short enough (0.45 m) to end in the air, seen by a camera aimed lower (look-at z 0.30
// m): a pick is too near the end 50 mm before it, not 120 mm before it, and one past it needs
// the extended line. The end is placed where the rope's is.
TEST(GraspSelection, ASectionEndingInViewJustPastTheGraspPointIsTooShort) {
  Scenario sc = testing::paper_scenario("rod1_rope1");
  sc.rope.properties.length_m = 0.45;
  sc.camera.look_at_m.z() = 0.30;
  const auto e = testing::estimated_drape(sc, sc.seed);
  ASSERT_TRUE(e);
  const auto& [drape, rod, rope] = *e;
  const Eigen::Vector3d true_end = drape.world->rope_centreline().back();
  ASSERT_GT(true_end.z(), 0.05) << "the rope's end should hang in the air";
  const HueSegmenter segmenter(rope.hue, RopeEstimationConfig{}.gate);
  const GraspSelectionConfig cfg;
  auto sections = find_rope_sections(drape.frame, rod, rope, cfg, segmenter);
  ASSERT_TRUE(sections.ok()) << sections.error().brief();
  const auto at = [&](double l) {
    auto p = point_on_section(drape.frame, rod, rope, sections->active_px, l, cfg);
    EXPECT_TRUE(p.ok()) << p.error().brief();
    return p.value();
  };
  const SectionPoint near_top = at(0.1);
  const double line = near_top.line_length_m;
  EXPECT_LT((near_top.end_world - true_end).norm(), 0.015) << near_top.end_world.transpose();
  const int rows = drape.frame.color.rows;
  EXPECT_FALSE(section_too_short(at(line - 0.12), line - 0.12, rows, cfg));
  EXPECT_TRUE(section_too_short(at(line - 0.05), line - 0.05, rows, cfg));
  const SectionPoint past = at(line + 0.02);
  EXPECT_TRUE(past.extrapolated);
  EXPECT_TRUE(section_too_short(past, line + 0.02, rows, cfg));
}

// A line that ends at the image's bottom edge ends where the view does, and one that ends near
// the tabletop where the rope meets the table: neither is the rope's end.
TEST(GraspSelection, ALineEndingAtTheImagesEdgeOrTheTableIsNotTooShort) {
  const GraspSelectionConfig cfg;
  const int rows = 720;
  SectionPoint p;
  p.line_length_m = 0.25;
  p.line_px = {{600, 300}, {600, 500}};
  p.end_world = Eigen::Vector3d(0.47, 0.0, 0.15);
  EXPECT_TRUE(section_too_short(p, 0.22, rows, cfg));   // 30 mm past the grasp, in the air
  EXPECT_FALSE(section_too_short(p, 0.15, rows, cfg));  // 100 mm past it
  p.end_world.z() = 0.5 * cfg.table_clearance_m;
  EXPECT_FALSE(section_too_short(p, 0.22, rows, cfg));
  p.extrapolated = true;  // a line extended to reach l_gp is short wherever it ends in view
  EXPECT_TRUE(section_too_short(p, 0.26, rows, cfg));
  p.end_world.z() = 0.15;
  p.line_px.back().y = rows - cfg.image_bottom_margin_px;
  EXPECT_FALSE(section_too_short(p, 0.26, rows, cfg));
  p.extrapolated = false;
  EXPECT_FALSE(section_too_short(p, 0.22, rows, cfg));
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
