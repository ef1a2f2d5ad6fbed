#pragma once
// Wrap quality (paper §IV-D): the height h of the last wrap and the advance ratio q_a, the two
// feedback signals, plus a crossing check the paper did not have.
//
// The image is rotated so the rod's lower outline is horizontal; the rope is the hue-range
// mask. Height: rows from 2d above the lower edge to `below_rod_m` below it, scanned from the
// right: the first d rope pixels (the hanging active section) are dropped, the next run is kept
// (the last wrap; the paper kept it only when shorter than d, but where the last wrap passes
// under the rod it runs sideways), the rest is dropped; the lowest point of the kept pieces (the
// largest, and any other of at least d² pixels: a loose turn's loop) below the edge is the
// valley; h = its distance below the edge, at least d/2: a turn passing under the rod has its
// centreline a rope radius below the edge, and a valley read higher (or nothing of the last wrap
// below the rod) means its lowest part was hidden. Advance: each row of the rod's face, from the
// right: the first rope run is the last wrap (S_r += d); a run longer than 1.5 d (the paper's
// rule) or wider than one strand's run (the face's median) by more than d/2 means the last two
// wraps touch or overlap (no gap); otherwise the gap to the next run on its left is their centre
// spacing minus d (S_g), unless the row has no second run (the rod's end). q_a = S_g / (S_g +
// S_r) over the face; the gap reported is the rows' mean within `gap_window_rope_diameters` d of
// the row where the rod's front meridian (level with its axis, facing the camera) lies, where the
// truth measures it; the face's mean where no row there measured one.
// Widths come from d and centres rather than the paper's raw run lengths because a
// strand's edge pixels blend with the rod's colour and leave the hue range (~2 px per strand).
// Crossing: the rope runs on the rod's face are linked row to row into strands; two strands
// whose fitted lines meet on the rod's face with slopes differing by more than
// `crossing_min_slope_diff` cross; and rope on the rod's face beyond the hanging active
// section (which continues the last wrap) means the last wrap went back over earlier turns —
// unless the section, followed up row by row, is the face's rightmost strand (a turn that
// sprang forward, its section slanting back under the rod) without meeting another strand below
// the rod (where an earlier turn's end joins the section, which of the two it continues is not
// in the image: read as gone back) —
// and the gap is then the hanging section's signed distance from the rightmost of them minus d
// (the truth's front gap: a turn laid exactly over the previous one reads −d), measured in the
// row where the rod's front meridian (level with its axis, facing the camera) lies. So does a
// section that meets another strand below the rod and hangs under a strand of the front row's
// rightmost run of touching strands (two, or as many as its width holds, where the section's
// left edge stays within d/4 of its place in the row where it is looked for over the 2 d above;
// or its two rightmost strands where they lie at most d/2 apart and the section's right edge
// lies within d/4 of its place 2 d above) other than its rightmost: it continues that one, the
// last turn laid back beside the previous one (gap −(its centre's distance from the rightmost
// strand's + d)). A tight turn's section slanting on from the rightmost strand passes under the
// others without hanging straight.
// As in the paper, the advance runs toward the image's right.
// A fixed section the robot holds below the rod (`held`) hangs behind it, beside the hanging
// active section in the image, and would be the valley: rope pixels within 1.5 rope widths of
// its projection (of the triangle between its top, the grasp and the point level with the top
// above the grasp: a grasp along the rod pulls the top toward it) are dropped unless their depth
// puts them in front of the plane through the rod's axis that faces the camera, less r/2 (the last
// wrap passes under the axis; the section hangs r + d/2 behind it). Without depth (the D415's
// shadow of the nearer active section) they are dropped too. Only the height and the row 4 d below
// the rod where the hanging active section is looked for leave them out (on a thin rope that row
// meets a clamp's section): the gap and crossing checks see the section, and a hanging section that
// meets it below the rod is a turn that went back to its side.

#include "core/result.hpp"
#include "core/rgbd_frame.hpp"
#include "perception/debug_images.hpp"
#include "perception/estimates.hpp"
#include "perception/perception_config.hpp"

namespace ropewrap::perception {

//! Errors: kInvalidArgument (frame.validate(), a rope diameter below 1 px), kNotVisible (no rope
//! pixel on the rod's face: the rope is not on the rod), kRopeLost (rope on the face, but no row
//! where the last turn lies beside or against an earlier one: the wrap laid no turn).
Result<WrapQuality> check_wrap(const RgbdFrame& frame,
                               const RodEstimate& rod,
                               const RopeEstimate& rope,
                               const WrapQualityConfig& config,
                               const DebugWriter* debug = nullptr,
                               const HeldSection* held = nullptr);

}  // namespace ropewrap::perception
