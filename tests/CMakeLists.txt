find_package(GTest REQUIRED)
include(GoogleTest)

# ropewrap_test(<stage> <name> [libs]): tests/<stage>/<name>_test.cpp, linked to ropewrap::<stage>
# (when <stage> is a library; `app` tests run the CLI binary) and [libs],
# registered test by test with CTest (STYLE §11). Test data lives in tests/<stage>/testdata/.
function(ropewrap_test stage name)
  set(target ${stage}_${name}_test)
  add_executable(${target} ${stage}/${name}_test.cpp)
  if(TARGET ropewrap::${stage})
    target_link_libraries(${target} PRIVATE ropewrap::${stage})
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE GTest::gtest_main ropewrap_warnings ${ARGN})
  target_compile_definitions(${target} PRIVATE ROPEWRAP_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/${stage}/testdata"
                                               ROPEWRAP_CLI="$<TARGET_FILE:ropewrap>")
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 900)
endfunction()

ropewrap_test(core camera_model)
ropewrap_test(core pose)
ropewrap_test(core result)
ropewrap_test(core rgbd_frame opencv_imgcodecs)
ropewrap_test(core scenario)
ropewrap_test(planning spiral_path)
ropewrap_test(report image_page)
ropewrap_test(sim d415_noise)
ropewrap_test(sim wrap_metrics nlohmann_json::nlohmann_json)
ropewrap_test(sim sim_world opencv_aruco nlohmann_json::nlohmann_json)
ropewrap_test(sim scripted_wrap)
ropewrap_test(app cli ropewrap::core)
add_dependencies(app_cli_test ropewrap)
ropewrap_test(perception rod_estimation ropewrap::sim)
ropewrap_test(perception rope_estimation ropewrap::sim)
