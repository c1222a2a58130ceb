vsss_add_test(test_sim_match SOURCES match_runner_test.cpp LIBS vsss_sim)
