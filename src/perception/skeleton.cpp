#include "perception/skeleton.hpp"

#include <deque>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace ropewrap::perception {

cv::Mat skeletonize(const cv::Mat& mask) {
  // thinning passes over every pixel until nothing changes; a rope mask is sparse, so only its
  // bounding box (one pixel wider: thinning treats the border as background) is thinned
  cv::Mat skeleton = cv::Mat::zeros(mask.size(), CV_8UC1);
  const cv::Rect box = cv::boundingRect(mask);
  if (box.area() == 0) return skeleton;
  const cv::Rect padded =
      (box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect(0, 0, mask.cols, mask.rows);
  cv::Mat thin;
  cv::ximgproc::thinning(mask(padded), thin, cv::ximgproc::THINNING_ZHANGSUEN);
  thin.copyTo(skeleton(padded));
  return skeleton;
}

std::vector<std::vector<cv::Point>> skeleton_pieces(const cv::Mat& skeleton) {
  cv::Mat labels;
  const int n = cv::connectedComponents(skeleton, labels, 8, CV_32S);
  std::vector<std::vector<cv::Point>> pieces(std::max(0, n - 1));
  for (int v = 0; v < labels.rows; ++v) {
    const int* row = labels.ptr<int>(v);
    for (int u = 0; u < labels.cols; ++u) {
      if (row[u] > 0) pieces[row[u] - 1].emplace_back(u, v);
    }
  }
  return pieces;
}

std::vector<cv::Point> farthest_path(const cv::Mat& skeleton, cv::Point from) {
  const cv::Rect bounds(0, 0, skeleton.cols, skeleton.rows);
  if (!bounds.contains(from) || !skeleton.at<std::uint8_t>(from)) return {};
  cv::Mat parent(skeleton.size(), CV_32S, cv::Scalar(-1));
  std::deque<cv::Point> queue{from};
  parent.at<int>(from) = from.y * skeleton.cols + from.x;
  cv::Point last = from;
  while (!queue.empty()) {
    const cv::Point p = queue.front();
    queue.pop_front();
    last = p;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const cv::Point q(p.x + du, p.y + dv);
        if ((du || dv) && bounds.contains(q) && skeleton.at<std::uint8_t>(q) &&
            parent.at<int>(q) < 0) {
          parent.at<int>(q) = p.y * skeleton.cols + p.x;
          queue.push_back(q);
        }
      }
    }
  }
  std::vector<cv::Point> path;
  for (cv::Point p = last;;) {
    path.push_back(p);
    if (p == from) break;
    const int k = parent.at<int>(p);
    p = cv::Point(k % skeleton.cols, k / skeleton.cols);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace ropewrap::perception
