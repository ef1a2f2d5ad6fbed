find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(urdfdom REQUIRED)

ropewrap_stage(sim
  SOURCES d415_noise.cpp scripted_wrap.cpp sim_world.cpp wrap_metrics.cpp wrap_sweep.cpp
          detail/offscreen_renderer.cpp detail/rope_layout.cpp detail/rope_mechanics.cpp
          detail/scene_xml.cpp detail/urdf_scene.cpp
  PUBLIC_LINKS ropewrap::core ropewrap::planning
  PRIVATE_LINKS mujoco::mujoco OpenGL::EGL OpenGL::OpenGL urdfdom::urdfdom_model opencv_imgproc
                opencv_aruco nlohmann_json::nlohmann_json)
