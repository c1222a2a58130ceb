vsss_add_test(test_replay_replay SOURCES reexecution_test.cpp LIBS vsss_sim_recording SQLite::SQLite3)
