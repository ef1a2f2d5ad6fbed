#pragma once
// The KDL side of ArmModel, for this stage's solvers only (private to src/planning).

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "core/pose.hpp"
#include "planning/arm_model.hpp"

namespace ropewrap::planning {

struct ArmModel::Chain {
  KDL::Chain chain;
};

namespace detail {

inline Pose to_pose(const KDL::Frame& f) {
  Pose T = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    T.translation()(r) = f.p(r);
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = f.M(r, c);
  }
  return T;
}

inline KDL::Frame to_kdl(const Pose& T) {
  const auto& R = T.linear();
  return KDL::Frame(
      KDL::Rotation(
          R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
      KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

}  // namespace detail
}  // namespace ropewrap::planning
