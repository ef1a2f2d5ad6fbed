#pragma once
// Maximum inscribed rectangle of a binary mask (paper §III-A, Fig. "inscribed rectangle").
// OpenCV has none; this is the classic row-histogram + monotonic-stack algorithm, O(W H).

#include <array>
#include <opencv2/core/mat.hpp>

namespace ropewrap::perception {

//! Largest-area axis-aligned rectangle of non-zero pixels in a CV_8UC1 mask; empty when the
//! mask has none.
cv::Rect largest_inscribed_rect(const cv::Mat& mask);

//! The same for a rectangle aligned with direction `angle_rad` (image u axis rotated toward v):
//! the mask is rotated so that direction becomes horizontal, the rectangle found there and
//! its corners rotated back, as a polygon: top-left, top-right, bottom-right, bottom-left (in the
//! rotated frame). All zero when none is found.
std::array<cv::Point2f, 4> largest_inscribed_rotated_rect(const cv::Mat& mask, double angle_rad);

}  // namespace ropewrap::perception
