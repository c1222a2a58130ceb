vsss_add_test(test_sim_referee
  SOURCES
    command_sequence_test.cpp
    fouls_test.cpp
    placement_test.cpp
    side_swap_test.cpp
  LIBS vsss_sim)
