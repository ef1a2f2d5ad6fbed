#pragma once
// One-pixel skeletons of rope masks and paths along them (paper §IV-A, §IV-D).
// Thinning is OpenCV's Zhang-Suen (`cv::ximgproc::thinning`); the path search is a
// breadth-first search on the 8-connected skeleton pixels, written here because OpenCV has
// no graph search on images.

#include <opencv2/core/mat.hpp>
#include <vector>

namespace ropewrap::perception {

//! Zhang-Suen skeleton (CV_8UC1, 255 on the skeleton) of a binary mask.
cv::Mat skeletonize(const cv::Mat& mask);

//! Connected pieces of a skeleton (8-connectivity), each as its pixel list.
std::vector<std::vector<cv::Point>> skeleton_pieces(const cv::Mat& skeleton);

//! The shortest 8-connected path on `skeleton` from `from` to the skeleton pixel farthest
//! from it along the skeleton; `from` first. Empty when `from` is not on the skeleton.
std::vector<cv::Point> farthest_path(const cv::Mat& skeleton, cv::Point from);

}  // namespace ropewrap::perception
