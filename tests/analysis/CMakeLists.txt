vsss_add_test(test_analysis
  SOURCES
    csv_test.cpp
    damage_test.cpp
    planning_test.cpp
    play_test.cpp
    roles_test.cpp
    timing_test.cpp
    trees_test.cpp
  LIBS vsss_analysis fmt::fmt)
