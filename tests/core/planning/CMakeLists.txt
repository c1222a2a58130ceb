vsss_add_test(test_core_planning
  SOURCES rrt_planner_test.cpp projection_test.cpp determinism_test.cpp tree_export_test.cpp
          ball_prediction_test.cpp rrt_seed_test.cpp planning_test_geometry.cpp
  LIBS vsss_planning)
