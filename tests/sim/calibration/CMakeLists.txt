vsss_add_test(test_sim_calibration SOURCES calibration_test.cpp LIBS vsss_sim nlohmann_json::nlohmann_json)
