# Numbered examples of the library API (STYLE §14): built by default, each run once by CTest.
foreach(example 01_perceive_scene 02_plan_wrap 03_feedback_loop)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE ropewrap::core ropewrap::perception ropewrap::planning
                        ropewrap::control ropewrap::sim ropewrap_warnings)
  if(ROPEWRAP_BUILD_TESTS)
    add_test(NAME Example.${example} COMMAND example_${example})
  endif()
endforeach()
