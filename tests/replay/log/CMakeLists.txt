vsss_add_test(test_replay_log
  SOURCES
    test_codec.cpp
    test_damage.cpp
    test_kill.cpp
    test_metadata.cpp
    test_reencode.cpp
    test_round_trip.cpp
    test_size.cpp
  LIBS vsss_replay vsss_sim_recording SQLite::SQLite3)
