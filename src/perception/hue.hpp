#pragma once
// Hue statistics done right for the paper's colour steps (§III-B): a chroma gate first (grey,
// white and dark pixels have a random hue), then circular handling so a red rope, whose hue
// wraps through 0/180, splits and fits like any other colour.
//
// Hues are OpenCV's 0-180 units. A histogram is "rotated" by an offset so that its widest
// empty arc sits at the ends; Otsu and the Gaussian fit then run on an ordinary line.

#include <array>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "perception/perception_config.hpp"

namespace ropewrap::perception {

constexpr int kHueBins = 180;
using HueHistogram = std::array<double, kHueBins>;

//! CV_8UC1 mask of the pixels of an HSV image (CV_8UC3) that pass the gate, inside `roi_mask`
//! when it is not empty.
cv::Mat chroma_mask(const cv::Mat& hsv, const ChromaGate& gate, const cv::Mat& roi_mask = {});

//! Histogram of the hues of the non-zero pixels of `mask`.
HueHistogram hue_histogram(const cv::Mat& hsv, const cv::Mat& mask);

//! Offset (bins) to add to a hue so the histogram's widest run of near-empty bins is split
//! across the ends: rotated(h) = (h + offset) mod 180.
int rotation_offset(const HueHistogram& hist);

//! The histogram with bin h moved to (h + offset) mod 180.
HueHistogram rotate(const HueHistogram& hist, int offset);

//! Otsu's threshold of a (rotated) histogram: bins < t form one class, bins >= t the other.
int otsu_threshold(const HueHistogram& hist);

struct Gaussian {
  double mu{0};  //!< [bins of the histogram it was fitted on]
  double sigma{0};
  double amplitude{0};
};

//! Least-squares fit of A exp(-(h - mu)^2 / (2 sigma^2)) to the normalised bins [lo, hi) of a
//! rotated histogram (Levenberg-Marquardt, started from the moments).
Gaussian fit_gaussian(const HueHistogram& hist, int lo, int hi);

//! Circular mean hue [0, 180) of the non-zero pixels of `mask`.
double circular_mean_hue(const cv::Mat& hsv, const cv::Mat& mask);

//! Circular distance between two hues [0, 90].
double hue_distance(double a, double b);

}  // namespace ropewrap::perception
