# Perception (paper §III, §IV-A, §IV-D): pure functions of frames + config. Links core and
# image/geometry libraries only; never the simulator (DESIGN §1).
ropewrap_stage(perception
  SOURCES camera_localisation.cpp cylinder_fit.cpp dbscan.cpp debug_images.cpp estimates.cpp hue.cpp
          inscribed_rectangle.cpp point_cloud.cpp grasp_selection.cpp rod_estimation.cpp rope_estimation.cpp rope_segmenter.cpp skeleton.cpp wrap_quality.cpp
  PUBLIC_LINKS ropewrap::core opencv_core nlohmann_json::nlohmann_json
  PRIVATE_LINKS opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_aruco opencv_dnn opencv_ximgproc)
