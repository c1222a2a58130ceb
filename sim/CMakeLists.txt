# The simulator, in three layers: the physics and the camera model (Box2D, PRIVATE: its headers
# reach only physics_world.cpp); the match (referee, teams, the runner); and the recording of a
# match into a match log, which alone needs the replay module.
find_package(box2d REQUIRED)

add_library(vsss_sim_physics STATIC physics_world.cpp vision_model.cpp)
target_link_libraries(vsss_sim_physics PUBLIC vsss_control vsss_geometry vsss_world
                                       PRIVATE box2d::box2d)

add_library(vsss_sim STATIC match_runner.cpp referee.cpp team_controller.cpp)
target_link_libraries(vsss_sim PUBLIC vsss_sim_physics vsss_core)

add_library(vsss_sim_recording STATIC match_recording.cpp)
target_link_libraries(vsss_sim_recording PUBLIC vsss_sim vsss_replay)

vsss_check_headers(vsss_sim_physics ${CMAKE_CURRENT_SOURCE_DIR}/physics_settings.h
                   ${CMAKE_CURRENT_SOURCE_DIR}/physics_world.h
                   ${CMAKE_CURRENT_SOURCE_DIR}/vision_model.h)
vsss_check_headers(vsss_sim ${CMAKE_CURRENT_SOURCE_DIR}/match_runner.h
                   ${CMAKE_CURRENT_SOURCE_DIR}/referee.h ${CMAKE_CURRENT_SOURCE_DIR}/team_controller.h)
vsss_check_headers(vsss_sim_recording ${CMAKE_CURRENT_SOURCE_DIR}/match_recording.h)
