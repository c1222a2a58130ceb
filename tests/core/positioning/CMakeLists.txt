vsss_add_test(test_core_positioning
  SOURCES delaunay_positioning_test.cpp positioning_file_test.cpp shipped_positioning_test.cpp
  LIBS vsss_positioning)
