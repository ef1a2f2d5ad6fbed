ropewrap_stage(control
  SOURCES controller_config.cpp feedback.cpp fixed_section.cpp session.cpp session_record.cpp
  PUBLIC_LINKS ropewrap::core ropewrap::perception ropewrap::planning ropewrap::robot
  PRIVATE_LINKS yaml-cpp nlohmann_json::nlohmann_json)
