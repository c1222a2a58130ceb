vsss_add_test(test_replay_log
  SOURCES
    chunk_damage_test.cpp
    codec_test.cpp
    damage_test.cpp
    kill_test.cpp
    metadata_test.cpp
    output_test.cpp
    reencode_test.cpp
    round_trip_test.cpp
    size_test.cpp
    summary_test.cpp
  LIBS vsss_replay vsss_sim_recording SQLite::SQLite3)
