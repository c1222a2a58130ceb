vsss_add_test(test_core_world SOURCES world_model_test.cpp LIBS vsss_world)
