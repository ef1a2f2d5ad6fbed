find_package(CLI11 REQUIRED)
add_executable(ropewrap main.cpp perceive.cpp plan.cpp session_commands.cpp sim_commands.cpp sweep.cpp)
target_link_libraries(ropewrap PRIVATE ropewrap::core ropewrap::perception ropewrap::planning ropewrap::sim ropewrap::control ropewrap::report CLI11::CLI11
                      nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc ropewrap_warnings)
