vsss_add_test(test_sim_physics
  SOURCES
    robot_drive_test.cpp
    ball_test.cpp
    containment_test.cpp
    determinism_test.cpp
    legacy_profile_test.cpp
    physics_jitter_test.cpp
    physics_profile_test.cpp
    vision_model_test.cpp
  LIBS vsss_sim_physics)
