find_package(orocos_kdl REQUIRED)
find_package(NLopt REQUIRED CONFIG PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt NO_DEFAULT_PATH)
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)

ropewrap_stage(planning
  SOURCES arm_model.cpp aux_motions.cpp collision_checker.cpp ik_solver.cpp robot_tree.cpp feasibility_search.cpp spiral_path.cpp trajectory.cpp wrap_motion.cpp wrap_path.cpp wrap_planner.cpp fixed_section_hold.cpp detail/motion_steps.cpp
  PUBLIC_LINKS ropewrap::core
  PRIVATE_LINKS ${orocos_kdl_LIBRARIES} NLopt::nlopt urdfdom::urdfdom_model fcl)
target_include_directories(ropewrap_planning PRIVATE ${orocos_kdl_INCLUDE_DIRS})
