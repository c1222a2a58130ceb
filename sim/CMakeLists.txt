# The simulator. Box2D's headers reach only physics_world.cpp (PRIVATE), so the rest of the
# build, and whoever links vsss_sim, never sees them.
find_package(box2d REQUIRED)

add_library(vsss_sim STATIC
  calibration_comparison.cpp
  calibration_trial.cpp
  physics_jitter.cpp
  physics_profile.cpp
  physics_world.cpp
  referee.cpp
  vision_model.cpp
  wheel_drive.cpp
)
target_link_libraries(vsss_sim PUBLIC vsss_core PRIVATE box2d::box2d)
target_sources(vsss_sim PRIVATE match_recording.cpp match_runner.cpp team_controller.cpp)
# A simulated match is recorded in the match log's format (sim/match_recording.h).
target_link_libraries(vsss_sim PUBLIC vsss_replay)
