vsss_add_test(test_sim_univector
  SOURCES
    univector_field_test.cpp
    univector_team_test.cpp
  LIBS vsss_sim)
