vsss_add_test(test_analysis
  SOURCES
    test_csv.cpp
    test_damage.cpp
    test_planning.cpp
    test_play.cpp
    test_roles.cpp
    test_timing.cpp
    test_trees.cpp
  LIBS vsss_analysis fmt::fmt)
