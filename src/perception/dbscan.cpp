#include "perception/dbscan.hpp"

#include "perception/detail/kd_tree.hpp"

namespace ropewrap::perception {
namespace {

using CloudAdaptor = detail::PointsAdaptor<Eigen::Vector3f>;
using Tree = detail::KdTree<Eigen::Vector3f>;

}  // namespace

std::vector<int> dbscan(const std::vector<Eigen::Vector3f>& points, double eps_m, int min_points) {
  std::vector<int> label(points.size(), -2);  // -2 unvisited, -1 noise
  if (points.empty()) return {};
  CloudAdaptor cloud{points};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  const float r2 = static_cast<float>(eps_m * eps_m);
  std::vector<std::pair<unsigned, float>> nb;
  nanoflann::SearchParams params;
  params.sorted = false;
  int next = 0;
  std::vector<std::size_t> frontier;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (label[i] != -2) continue;
    if (static_cast<int>(tree.radiusSearch(points[i].data(), r2, nb, params)) < min_points) {
      label[i] = -1;
      continue;
    }
    const int c = next++;
    label[i] = c;
    frontier.clear();
    for (const auto& n : nb) frontier.push_back(n.first);
    while (!frontier.empty()) {
      const std::size_t j = frontier.back();
      frontier.pop_back();
      if (label[j] == -1) label[j] = c;  // border point
      if (label[j] != -2) continue;
      label[j] = c;
      if (static_cast<int>(tree.radiusSearch(points[j].data(), r2, nb, params)) >= min_points) {
        for (const auto& n : nb) {
          if (label[n.first] < 0) frontier.push_back(n.first);
        }
      }
    }
  }
  return label;
}

}  // namespace ropewrap::perception
