#include "control/fixed_section.hpp"

#include <algorithm>

#include "perception/grasp_selection.hpp"
#include "perception/rope_segmenter.hpp"
#include "planning/fixed_section_hold.hpp"
#include "planning/wrap_path.hpp"

namespace ropewrap::control {
namespace {

// the planner's rod frame (planning::WrapPlanner builds it from the same estimate)
Pose rod_pose(const perception::RodEstimate& rod) {
  return planning::rod_frame(rod.center_world, rod.axis_world.normalized());
}

}  // namespace

Result<double> departure_axial_m(const RgbdFrame& frame,
                                 const perception::RodEstimate& rod,
                                 const perception::RopeEstimate& rope,
                                 const perception::RopeSections& sections,
                                 const perception::PerceptionConfig& config) {
  const double below_edge_m = std::max(0.02, 2 * rope.diameter_m);
  auto leave = perception::point_on_section(
      frame, rod, rope, sections.active_px, below_edge_m, config.grasp);
  if (!leave) return leave.error();
  return (rod_pose(rod).inverse() * leave->point_world).y();
}

Result<double> fixed_section_axial_m(const RgbdFrame& first,
                                     const perception::RodEstimate& rod,
                                     const perception::RopeEstimate& rope,
                                     const perception::PerceptionConfig& config,
                                     int prewraps) {
  const perception::HueSegmenter segmenter(rope.hue, config.rope.gate);
  auto sections = perception::find_rope_sections(first, rod, rope, config.grasp, segmenter);
  if (!sections) return sections.error();
  auto b = departure_axial_m(first, rod, rope, sections.value(), config);
  if (!b) return b.error();
  return planning::fixed_section_axial_m(b.value(), rope.diameter_m, prewraps);
}

Eigen::Vector3d behind_rod(const perception::RodEstimate& rod,
                           const perception::RopeEstimate& rope,
                           double axial_m,
                           double z_m) {
  const double behind = -(rod.radius_m + 0.5 * rope.diameter_m);
  return rod_pose(rod) * Eigen::Vector3d(behind, axial_m, z_m);
}

perception::HeldSection clamped_section(const perception::RodEstimate& rod,
                                        const perception::RopeEstimate& rope,
                                        double axial_m,
                                        double clamp_below_rod_m) {
  return {behind_rod(rod, rope, axial_m, 0),
          behind_rod(rod, rope, axial_m, -rod.radius_m - clamp_below_rod_m)};
}

}  // namespace ropewrap::control
