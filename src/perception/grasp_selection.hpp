#pragma once
// Grasp point selection (paper §IV-A): where the grippers take the rope's two sections.
//
// Sub-image: the rod box widened on both sides and extended to the image bottom. M1 from the
// segmenter, M2 from a looser hue threshold; every vertical run of M2 that touches M1 joins it
// (the paper's fusion rule, i.e. hysteresis thresholding). The fused mask is thinned
// (Zhang-Suen); the skeleton pieces below the rod's lower edge are the candidate lines, each
// traced from its end at the rod downward; the two longest are the sections, the one toward
// the robot's right arm (world -y) being the fixed one. With one line, it is the active section
// (the fixed one is held close under the rod, behind it, as in the paper's setup).
//
// Along a line, each pixel's 3-D point is its depth (moved from the rope's surface to its
// centre) where valid and near the rope plane, else the intersection of its ray with the rope
// plane: the vertical plane through the rod's front tangent line, offset by d/2 (the paper's
// assumption that the sections hang tangent to the rod). Arc length starts where the line
// passes the rod's lower edge height; a line that ends before l_gp is extended straight along
// its last part.

#include "core/result.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/debug_images.hpp"
#include "perception/estimates.hpp"
#include "perception/perception_config.hpp"
#include "perception/rope_segmenter.hpp"

namespace ropewrap::perception {

struct GraspRequest {
  double l_gp_active_m{0.19};  //!< paper: L = 2 pi R + L'
  double l_gp_fixed_m{0.013};  //!< paper: 13 mm
};

//! The rope's hanging sections in one frame: segmentation, fusion and thinning, the costly part
//! (~20 ms at 1280x720), done once per frame; points along them are then cheap.
//! Errors: kInvalidArgument (frame), kNotVisible (no rope line below the rod of at least
//! min_line_px), and the segmenter's errors.
Result<RopeSections> find_rope_sections(const RgbdFrame& frame,
                                        const RodEstimate& rod,
                                        const RopeEstimate& rope,
                                        const GraspSelectionConfig& config,
                                        const RopeSegmenter& segmenter,
                                        const DebugWriter* debug = nullptr);

//! The point at arc length l_gp below the rod's lower edge along one section line of `frame`
//! (from find_rope_sections). Errors: kInvalidArgument (l_gp not in (0, 2] m, a line of fewer
//! than 2 pixels).
Result<SectionPoint> point_on_section(const RgbdFrame& frame,
                                      const RodEstimate& rod,
                                      const RopeEstimate& rope,
                                      const std::vector<cv::Point>& line_px,
                                      double l_gp_m,
                                      const GraspSelectionConfig& config);

//! Whether the rope of `point`'s section (point_on_section at `l_gp_m` on a frame of
//! `image_rows` rows) ends in view too short for a pick at l_gp: its line ends above the image's
//! bottom margin (where the rope does, not the view), and either had to be extended to reach l_gp
//! or ends less than min_tail_m past it with its end hanging higher than table_clearance_m above
//! the tabletop (a line ending lower meets the table, which holds the rest of the rope).
bool section_too_short(const SectionPoint& point,
                       double l_gp_m,
                       int image_rows,
                       const GraspSelectionConfig& config);

//! Both grasp points: find_rope_sections, then point_on_section at each l_gp.
//! Errors: kInvalidArgument (frame, or l_gp not in (0, 2] m), kNotVisible (no rope line below
//! the rod of at least min_line_px), and the segmenter's errors.
Result<GraspSelection> select_grasp(const RgbdFrame& frame,
                                    const RodEstimate& rod,
                                    const RopeEstimate& rope,
                                    const GraspRequest& request,
                                    const GraspSelectionConfig& config,
                                    const RopeSegmenter& segmenter,
                                    const DebugWriter* debug = nullptr);

}  // namespace ropewrap::perception
