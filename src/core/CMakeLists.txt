find_package(urdfdom REQUIRED)
ropewrap_stage(core
  SOURCES atomic_file.cpp camera_model.cpp count_text.cpp data_paths.cpp fiducial_marker.cpp pose.cpp result.cpp rgbd_frame.cpp
          joint_values.cpp rope_properties.cpp scenario.cpp scenario_variants.cpp urdf_file.cpp
  PUBLIC_LINKS Eigen3::Eigen opencv_core urdfdom::urdfdom_model
  PRIVATE_LINKS opencv_imgcodecs yaml-cpp)
