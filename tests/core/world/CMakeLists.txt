vsss_add_test(test_core_world
  SOURCES world_model_test.cpp outlier_rejection_test.cpp latency_compensation_test.cpp
          filter_noise_test.cpp filter_memory_test.cpp world_config_test.cpp
  LIBS vsss_core)
