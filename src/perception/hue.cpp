#include "perception/hue.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "perception/detail/least_squares.hpp"

namespace ropewrap::perception {

cv::Mat chroma_mask(const cv::Mat& hsv, const ChromaGate& gate, const cv::Mat& roi_mask) {
  cv::Mat mask;
  cv::inRange(
      hsv, cv::Scalar(0, gate.min_saturation, gate.min_value), cv::Scalar(180, 255, 255), mask);
  if (!roi_mask.empty()) cv::bitwise_and(mask, roi_mask, mask);
  return mask;
}

HueHistogram hue_histogram(const cv::Mat& hsv, const cv::Mat& mask) {
  HueHistogram h{};
  for (int v = 0; v < hsv.rows; ++v) {
    const auto* px = hsv.ptr<cv::Vec3b>(v);
    const auto* m = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < hsv.cols; ++u) {
      if (m[u]) h[std::min<int>(px[u][0], kHueBins - 1)] += 1;
    }
  }
  return h;
}

int rotation_offset(const HueHistogram& hist) {
  double total = 0;
  for (double b : hist) total += b;
  const double empty = 1e-4 * total;
  // longest circular run of bins at or below `empty`; its middle goes to bin 0
  int best_len = -1, best_start = 0;
  for (int start = 0; start < kHueBins; ++start) {
    if (hist[start] > empty || hist[(start + kHueBins - 1) % kHueBins] <= empty) continue;
    int len = 0;
    while (len < kHueBins && hist[(start + len) % kHueBins] <= empty) ++len;
    if (len > best_len) best_len = len, best_start = start;
  }
  if (best_len < 0) {  // no empty bin: cut at the smallest bin
    best_start = static_cast<int>(std::min_element(hist.begin(), hist.end()) - hist.begin());
    best_len = 1;
  }
  const int middle = (best_start + best_len / 2) % kHueBins;
  return (kHueBins - middle) % kHueBins;
}

HueHistogram rotate(const HueHistogram& hist, int offset) {
  HueHistogram r{};
  for (int h = 0; h < kHueBins; ++h) r[(h + offset) % kHueBins] = hist[h];
  return r;
}

int otsu_threshold(const HueHistogram& hist) {
  double total = 0, sum = 0;
  for (int h = 0; h < kHueBins; ++h) total += hist[h], sum += h * hist[h];
  double w0 = 0, sum0 = 0, best = -1;
  int t_best = kHueBins / 2;
  for (int t = 1; t < kHueBins; ++t) {
    w0 += hist[t - 1];
    sum0 += (t - 1) * hist[t - 1];
    const double w1 = total - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double m0 = sum0 / w0, m1 = (sum - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) best = between, t_best = t;
  }
  return t_best;
}

namespace {
struct GaussResidual : detail::DynamicResidual {
  std::vector<double> x, y;
  int inputs() const { return 3; }
  int values() const { return static_cast<int>(x.size()); }
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& f) const {
    const double s = std::max(1e-3, std::abs(p[2]));
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double z = (x[i] - p[1]) / s;
      f[static_cast<int>(i)] = p[0] * std::exp(-0.5 * z * z) - y[i];
    }
    return 0;
  }
};
}  // namespace

Gaussian fit_gaussian(const HueHistogram& hist, int lo, int hi) {
  GaussResidual f;
  double total = 0, m = 0;
  for (int h = lo; h < hi; ++h) total += hist[h], m += h * hist[h];
  Gaussian g;
  if (total <= 0) return g;
  m /= total;
  double var = 0, peak = 0;
  for (int h = lo; h < hi; ++h)
    var += hist[h] * (h - m) * (h - m), peak = std::max(peak, hist[h] / total);
  // pad the fitted interval by 3 empty bins on each side so a narrow peak still constrains sigma
  for (int h = std::max(0, lo - 3); h < std::min(kHueBins, hi + 3); ++h) {
    f.x.push_back(h);
    f.y.push_back(h >= lo && h < hi ? hist[h] / total : 0.0);
  }
  Eigen::VectorXd p(3);
  p << peak, m, std::max(0.5, std::sqrt(var / total));
  if (f.x.size() >= 3) {
    Eigen::NumericalDiff<GaussResidual> nd(f);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<GaussResidual>> lm(nd);
    lm.minimize(p);
  }
  g.amplitude = p[0];
  g.mu = p[1];
  g.sigma = std::abs(p[2]);
  if (!std::isfinite(g.mu) || g.mu < lo - 3 || g.mu > hi + 3) {  // fall back to the moments
    g.mu = m;
    g.sigma = std::sqrt(var / total);
  }
  return g;
}

double circular_mean_hue(const cv::Mat& hsv, const cv::Mat& mask) {
  double c = 0, s = 0;
  for (int v = 0; v < hsv.rows; ++v) {
    const auto* px = hsv.ptr<cv::Vec3b>(v);
    const auto* m = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < hsv.cols; ++u) {
      if (!m[u]) continue;
      const double a = px[u][0] * (2 * CV_PI / kHueBins);
      c += std::cos(a), s += std::sin(a);
    }
  }
  double h = std::atan2(s, c) * kHueBins / (2 * CV_PI);
  return h < 0 ? h + kHueBins : h;
}

double hue_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), static_cast<double>(kHueBins));
  return std::min(d, kHueBins - d);
}

}  // namespace ropewrap::perception
