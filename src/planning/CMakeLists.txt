ropewrap_stage(planning
  SOURCES spiral_path.cpp
  PUBLIC_LINKS ropewrap::core)
