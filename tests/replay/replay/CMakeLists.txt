vsss_add_test(test_replay_replay SOURCES test_reexecution.cpp LIBS vsss_sim_recording SQLite::SQLite3)
