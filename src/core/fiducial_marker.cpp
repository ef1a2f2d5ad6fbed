#include "core/fiducial_marker.hpp"

#include <urdf_model/model.h>
#include <yaml-cpp/yaml.h>

#include "core/units.hpp"
#include "core/urdf_file.hpp"

namespace ropewrap {

Result<FiducialMarker> load_fiducial_marker(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    return make_error(ErrorCode::kFileNotFound,
                      "marker description " + path.string() + " does not exist");
  }
  YAML::Node y;
  try {
    y = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::kParseError,
                      "marker description " + path.string() + ": " + e.what());
  }
  FiducialMarker m;
  for (const char* key : {"dictionary", "id", "size_mm", "parent_link", "xyz_m", "rpy_deg"}) {
    if (!y[key])
      return make_error(ErrorCode::kParseError, path.string() + ": missing key '" + key + "'");
  }
  try {
    m.dictionary = y["dictionary"].as<std::string>();
    m.id = y["id"].as<int>();
    m.size_m = mm_to_m(y["size_mm"].as<double>());
    m.parent_link = y["parent_link"].as<std::string>();
    const auto xyz = y["xyz_m"].as<std::vector<double>>();
    const auto rpy = y["rpy_deg"].as<std::vector<double>>();
    if (xyz.size() != 3 || rpy.size() != 3) {
      return make_error(ErrorCode::kParseError,
                        path.string() + ": xyz_m and rpy_deg need 3 numbers each");
    }
    m.T_parent_marker = pose_from_xyz_rpy({xyz[0], xyz[1], xyz[2]},
                                          Eigen::Vector3d(rpy[0], rpy[1], rpy[2]) * kPi / 180);
  } catch (const YAML::Exception& e) {
    return make_error(ErrorCode::kParseError, path.string() + ": " + e.what());
  }
  if (m.dictionary != "DICT_4X4_50") {
    return make_error(ErrorCode::kInvalidArgument,
                      path.string() + ": dictionary '" + m.dictionary + "', expected DICT_4X4_50");
  }
  if (!(m.size_m > 0.005 && m.size_m < 0.5)) {
    return make_error(
        ErrorCode::kInvalidArgument,
        path.string() + ": size_mm " + std::to_string(m_to_mm(m.size_m)) + " outside (5, 500)");
  }
  return m;
}

Result<Pose> fixed_link_pose(const std::filesystem::path& urdf_path, const std::string& link) {
  auto loaded = load_urdf(urdf_path);
  if (!loaded) return loaded.error();
  const std::shared_ptr<urdf::ModelInterface> model = loaded.value();
  urdf::LinkConstSharedPtr l = model->getLink(link);
  if (!l)
    return make_error(ErrorCode::kInvalidArgument,
                      urdf_path.string() + " has no link '" + link + "'");
  Pose T_root_link = Pose::Identity();
  while (l->parent_joint) {
    const urdf::Joint& j = *l->parent_joint;
    if (j.type != urdf::Joint::FIXED) {
      return make_error(ErrorCode::kInvalidArgument,
                        "link '" + link + "' moves with joint '" + j.name +
                            "'; a marker must sit on a link fixed to the root");
    }
    const auto& o = j.parent_to_joint_origin_transform;
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
    T.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                     .toRotationMatrix();
    T_root_link = T * T_root_link;
    l = l->getParent();
  }
  return T_root_link;
}

Result<Pose> marker_world_pose(const FiducialMarker& marker,
                               const std::filesystem::path& urdf_path) {
  auto T_world_link = fixed_link_pose(urdf_path, marker.parent_link);
  if (!T_world_link) return T_world_link.error();
  return Pose(T_world_link.value() * marker.T_parent_marker);
}

}  // namespace ropewrap
