find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)

ropewrap_stage(sim
  SOURCES arm_wrap.cpp d415_noise.cpp scripted_wrap.cpp sim_backend.cpp sim_world.cpp wrap_metrics.cpp wrap_sweep.cpp
          detail/offscreen_renderer.cpp detail/rope_layout.cpp detail/rope_mechanics.cpp
          detail/scene_xml.cpp
  PUBLIC_LINKS ropewrap::core ropewrap::planning ropewrap::robot ropewrap::control
  PRIVATE_LINKS mujoco::mujoco OpenGL::EGL OpenGL::OpenGL opencv_imgproc
                opencv_aruco nlohmann_json::nlohmann_json)
