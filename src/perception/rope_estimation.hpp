#pragma once
// Rope estimation (paper §III-B): the rope's hue range and diameter from the rod rectangle Q'.
//
// The chroma-gated hues of Q' are split by Otsu on a histogram rotated so the cut falls in its
// widest empty arc (a red rope wraps through hue 0); the side holding the rod's hue is the rod,
// a least-squares Gaussian fitted to the other side gives the range mu +- 3 sigma. The paper's
// diameter is the short side of the minimum-area rectangle of the rope's largest piece in Q'
// (reported as diameter_px_on_rod); strands lying side by side on the rod (a pre-wrap) merge
// into a piece twice as wide, so the diameter used is the width of the single hanging section
// just below the rod (slant-corrected median run), falling back to the paper's where no
// section hangs there. Metres through the rope's own depth (or the rod front's).

#include "core/result.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/debug_images.hpp"
#include "perception/estimates.hpp"
#include "perception/perception_config.hpp"

namespace ropewrap::perception {

//! Errors: kInvalidArgument (frame.validate()), kNotVisible ("no rope on the rod": fewer than
//! min_rope_pixels of a second colour, or one hue peak only, which is also what a rope of the
//! rod's colour looks like), kAmbiguous (a fitted rope range that holds the rod's hue).
Result<RopeEstimate> estimate_rope(const RgbdFrame& frame,
                                   const RodEstimate& rod,
                                   const RopeEstimationConfig& config,
                                   const DebugWriter* debug = nullptr);

//! CV_8UC1 mask of the pixels whose hue lies in `range` and that pass `gate`, inside `roi`
//! when it is not empty (the paper's hue threshold).
cv::Mat hue_range_mask(const cv::Mat& hsv,
                       const HueRange& range,
                       const ChromaGate& gate,
                       const cv::Mat& roi = {});

}  // namespace ropewrap::perception
