ropewrap_stage(report
  SOURCES acceptance.cpp experiment_summary.cpp html.cpp image_page.cpp session_report.cpp
  PUBLIC_LINKS ropewrap::core ropewrap::control
  PRIVATE_LINKS nlohmann_json::nlohmann_json)
