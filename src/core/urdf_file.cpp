#include "core/urdf_file.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <sstream>

namespace ropewrap {

Result<std::shared_ptr<urdf::ModelInterface>> load_urdf(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in || !std::filesystem::is_regular_file(path)) {
    return make_error(ErrorCode::kFileNotFound,
                      "robot model " + path.string() + " cannot be opened");
  }
  std::stringstream text;
  text << in.rdbuf();
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model)
    return make_error(ErrorCode::kParseError,
                      "robot model " + path.string() + " is not a valid URDF");
  return model;
}

}  // namespace ropewrap
