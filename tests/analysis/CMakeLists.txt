# The analysis on staged logs; quality_live_test.cpp also plays a match (sim) to check that the
# figures of a match as it is played equal those of its log.
vsss_add_test(test_analysis
  SOURCES
    csv_test.cpp
    damage_test.cpp
    planning_test.cpp
    play_test.cpp
    quality_live_test.cpp
    quality_test.cpp
    roles_test.cpp
    sides_test.cpp
    timing_test.cpp
    trees_test.cpp
  LIBS vsss_analysis vsss_sim_recording fmt::fmt)
