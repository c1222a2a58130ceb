# The simulator, in three layers: the physics, its profiles and calibration against recorded
# trials, and the camera model (Box2D, PRIVATE: its headers reach only physics_world.cpp); the
# match (referee, teams, the runner); and the recording of a match into a match log, which alone
# needs the replay module.
find_package(box2d REQUIRED)

add_library(vsss_sim_physics STATIC
  calibration_comparison.cpp
  calibration_trial.cpp
  physics_jitter.cpp
  physics_profile.cpp
  physics_world.cpp
  vision_model.cpp
  wheel_drive.cpp)
target_link_libraries(vsss_sim_physics PUBLIC vsss_control vsss_geometry vsss_world
                                       PRIVATE box2d::box2d fmt::fmt)

add_library(vsss_sim STATIC match_runner.cpp referee.cpp team_controller.cpp
                           univector_team.cpp)
target_link_libraries(vsss_sim PUBLIC vsss_sim_physics vsss_core)

add_library(vsss_sim_recording STATIC match_recording.cpp)
target_link_libraries(vsss_sim_recording PUBLIC vsss_sim vsss_replay PRIVATE fmt::fmt)

foreach(header calibration_comparison calibration_trial physics_jitter physics_profile
               physics_settings physics_world vision_model wheel_drive)
  list(APPEND physics_headers ${CMAKE_CURRENT_SOURCE_DIR}/${header}.h)
endforeach()
vsss_check_headers(vsss_sim_physics ${physics_headers})
vsss_check_headers(vsss_sim ${CMAKE_CURRENT_SOURCE_DIR}/match_runner.h
                   ${CMAKE_CURRENT_SOURCE_DIR}/referee.h ${CMAKE_CURRENT_SOURCE_DIR}/team_controller.h
                   ${CMAKE_CURRENT_SOURCE_DIR}/univector_team.h)
vsss_check_headers(vsss_sim_recording ${CMAKE_CURRENT_SOURCE_DIR}/match_recording.h)
# Heavy third-party headers: a unit of their own (cmake/unity_build.cmake).
vsss_own_unit(physics_world.cpp)
