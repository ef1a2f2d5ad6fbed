#pragma once
// Reading a URDF file with urdfdom, once for the project (the marker's link pose, the arm
// chains, the robot tree all start here).

#include <filesystem>
#include <memory>

#include "core/result.hpp"

namespace urdf {
class ModelInterface;  //!< urdfdom's model (<urdf_model/model.h>, which the callers include)
}  // namespace urdf

namespace ropewrap {

//! Errors: kFileNotFound (cannot be opened), kParseError (not a valid URDF), each naming it.
Result<std::shared_ptr<urdf::ModelInterface>> load_urdf(const std::filesystem::path& path);

}  // namespace ropewrap
