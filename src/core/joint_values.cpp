#include "core/joint_values.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace ropewrap {

Result<JointValues> load_joint_values(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    return make_error(ErrorCode::kFileNotFound, "joint values " + path.string() + " do not exist");
  }
  JointValues out;
  try {
    const YAML::Node y = YAML::LoadFile(path.string());
    if (!y.IsMap())
      return make_error(ErrorCode::kParseError,
                        path.string() + ": expected a map of joint names to radians");
    for (const auto& kv : y) {
      const std::string name = kv.first.as<std::string>();
      const double v = kv.second.as<double>();
      if (!std::isfinite(v))
        return make_error(ErrorCode::kParseError, path.string() + ": '" + name + "' is not finite");
      out[name] = v;
    }
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::kParseError, path.string() + ": " + e.what());
  }
  return out;
}

Result<Eigen::VectorXd> select_joints(const JointValues& values,
                                      const std::vector<std::string>& names) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = values.find(names[i]);
    if (it == values.end())
      return make_error(ErrorCode::kMissingKey, "no value for joint '" + names[i] + "'");
    q[static_cast<Eigen::Index>(i)] = it->second;
  }
  return q;
}

}  // namespace ropewrap
