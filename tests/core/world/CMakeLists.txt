vsss_add_test(test_core_world
  SOURCES world_model_test.cpp latency_compensation_test.cpp filter_noise_test.cpp
          filter_memory_test.cpp delay_estimator_test.cpp
  LIBS vsss_world)
# The world model inside the team: a vision glitch changes no decision; its configuration.
vsss_add_test(test_core_world_in_team SOURCES outlier_rejection_test.cpp world_config_test.cpp
              LIBS vsss_team)
