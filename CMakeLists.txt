cmake_minimum_required(VERSION 3.25)
project(ropewrap VERSION 0.1.0 DESCRIPTION "Robotic rope wrapping by perception-motion synergy"
        LANGUAGES C CXX)

option(ROPEWRAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROPEWRAP_BUILD_BENCH "Build the Google Benchmark binary" ON)
option(ROPEWRAP_WITH_ROS "Build the ROS 1 backend (src/ros)" OFF)
option(ROPEWRAP_BUILD_FUZZ "Build only core, perception and the libFuzzer target (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings reach every ropewrap target through this one INTERFACE target (STYLE §15).
add_library(ropewrap_warnings INTERFACE)
target_compile_options(ropewrap_warnings INTERFACE -Wall -Wextra -Werror)

# ropewrap_stage(<stage> SOURCES ... LINKS ...): the library target of one src/<stage>/ folder,
# named ropewrap_<stage> with the alias ropewrap::<stage>. Includes are rooted at src/.
function(ropewrap_stage stage)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINKS;PRIVATE_LINKS" ${ARGN})
  add_library(ropewrap_${stage} ${ARG_SOURCES})
  add_library(ropewrap::${stage} ALIAS ropewrap_${stage})
  target_include_directories(ropewrap_${stage} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(ropewrap_${stage} PUBLIC ${ARG_PUBLIC_LINKS} PRIVATE ropewrap_warnings ${ARG_PRIVATE_LINKS})
endfunction()

# Data folders (robots/, scenarios/, config/) are found at run time relative to this root unless
# ROPEWRAP_DATA_DIR is set in the environment.
add_compile_definitions(ROPEWRAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco dnn ximgproc)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(ROPEWRAP_BUILD_FUZZ)
  # everything the fuzzer reaches is instrumented; the rest of the project is not built
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(src/core)
  add_subdirectory(src/perception)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(src/core)
add_subdirectory(src/perception)
add_subdirectory(src/planning)
add_subdirectory(src/robot)
add_subdirectory(src/control)
add_subdirectory(src/report)
add_subdirectory(src/sim)
add_subdirectory(apps/ropewrap)

if(ROPEWRAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)
if(ROPEWRAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
