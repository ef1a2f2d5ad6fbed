# libFuzzer target for the frame loader and the perception entry points (`make fuzz`). Needs
# clang; configured in its own build folder (build-fuzz/) with ROPEWRAP_BUILD_FUZZ=ON.
add_executable(frame_fuzzer frame_fuzzer.cpp)
target_compile_options(frame_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(frame_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(frame_fuzzer PRIVATE ropewrap::perception opencv_imgcodecs opencv_imgproc ropewrap_warnings)
