ropewrap_stage(core
  SOURCES atomic_file.cpp camera_model.cpp data_paths.cpp pose.cpp result.cpp rgbd_frame.cpp
          rope_properties.cpp scenario.cpp
  PUBLIC_LINKS Eigen3::Eigen opencv_core
  PRIVATE_LINKS opencv_imgcodecs yaml-cpp)
