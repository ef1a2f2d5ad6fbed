#pragma once
// Named joint values from a YAML map (`robots/<robot>/home.yaml`: joint name -> rad).

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace ropewrap {

using JointValues = std::map<std::string, double>;

//! Errors: kFileNotFound, kParseError (not a map of names to finite numbers, naming the key).
Result<JointValues> load_joint_values(const std::filesystem::path& path);

//! The values of `names` in that order. Error: kMissingKey naming the first absent joint.
Result<Eigen::VectorXd> select_joints(const JointValues& values,
                                      const std::vector<std::string>& names);

}  // namespace ropewrap
