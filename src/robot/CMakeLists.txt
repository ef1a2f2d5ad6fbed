ropewrap_stage(robot
  SOURCES recorded_camera.cpp
  PUBLIC_LINKS ropewrap::core ropewrap::planning)
