#include "perception/inscribed_rectangle.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ropewrap::perception {

cv::Rect largest_inscribed_rect(const cv::Mat& mask) {
  const int w = mask.cols;
  std::vector<int> height(w + 1, 0);  // height[w] = 0 is the stack's sentinel
  std::vector<int> stack;
  stack.reserve(w + 1);
  long best_area = 0;
  cv::Rect best;
  for (int v = 0; v < mask.rows; ++v) {
    const auto* row = mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u) height[u] = row[u] ? height[u] + 1 : 0;
    stack.clear();
    for (int u = 0; u <= w; ++u) {
      while (!stack.empty() && height[stack.back()] >= height[u]) {
        const int hgt = height[stack.back()];
        stack.pop_back();
        const int left = stack.empty() ? 0 : stack.back() + 1;
        const long area = static_cast<long>(hgt) * (u - left);
        if (area > best_area) {
          best_area = area;
          best = cv::Rect(left, v - hgt + 1, u - left, hgt);
        }
      }
      stack.push_back(u);
    }
  }
  return best;
}

std::array<cv::Point2f, 4> largest_inscribed_rotated_rect(const cv::Mat& mask, double angle_rad) {
  const cv::Point2f centre(0.5f * (mask.cols - 1), 0.5f * (mask.rows - 1));
  const double deg = angle_rad * 180.0 / CV_PI;
  // rotating the image by +deg (OpenCV: counter-clockwise on screen) makes direction angle
  // horizontal
  cv::Mat M = cv::getRotationMatrix2D(centre, deg, 1.0);
  const double c = std::abs(std::cos(angle_rad)), s = std::abs(std::sin(angle_rad));
  const int W = static_cast<int>(std::ceil(mask.cols * c + mask.rows * s));
  const int H = static_cast<int>(std::ceil(mask.cols * s + mask.rows * c));
  M.at<double>(0, 2) += 0.5 * (W - 1) - centre.x;
  M.at<double>(1, 2) += 0.5 * (H - 1) - centre.y;
  cv::Mat rotated;
  cv::warpAffine(mask, rotated, M, cv::Size(W, H), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  const cv::Rect r = largest_inscribed_rect(rotated);
  std::array<cv::Point2f, 4> out{};
  if (r.area() == 0) return out;
  cv::Mat Minv;
  cv::invertAffineTransform(M, Minv);
  const cv::Point2f corners[4] = {{float(r.x), float(r.y)},
                                  {float(r.x + r.width - 1), float(r.y)},
                                  {float(r.x + r.width - 1), float(r.y + r.height - 1)},
                                  {float(r.x), float(r.y + r.height - 1)}};
  for (int i = 0; i < 4; ++i) {
    const double x = corners[i].x, y = corners[i].y;
    out[i] = cv::Point2f(static_cast<float>(Minv.at<double>(0, 0) * x + Minv.at<double>(0, 1) * y +
                                            Minv.at<double>(0, 2)),
                         static_cast<float>(Minv.at<double>(1, 0) * x + Minv.at<double>(1, 1) * y +
                                            Minv.at<double>(1, 2)));
  }
  return out;
}

}  // namespace ropewrap::perception
