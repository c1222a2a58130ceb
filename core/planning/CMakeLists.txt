# Planning (OMPL RRT / RRT-Connect, ball prediction). OMPL's headers reach only rrt_planner.cpp.
# OMPL's pkg-config file forces -std=c++14 and its CMake config only sets variables
# (OMPL_LIBRARIES also names boost libraries we do not need, and OMPL_INCLUDE_DIRS lists
# /usr/include, which must never become a -isystem directory): take its one include directory
# and link the library by name. OMPL's headers include Eigen.
find_package(ompl QUIET)
if(NOT OMPL_INCLUDE_DIR)
  set(OMPL_INCLUDE_DIR /usr/include/ompl-1.5)
endif()

add_library(vsss_planning STATIC ball_prediction.cpp free_space.cpp rrt_planner.cpp rrt_seed.cpp)
target_include_directories(vsss_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(vsss_planning PUBLIC vsss_geometry vsss_trace vsss_clock
                                    PRIVATE ompl Eigen3::Eigen)
vsss_check_module_headers(vsss_planning)
# Heavy third-party headers: a unit of their own (cmake/unity_build.cmake).
vsss_own_unit(rrt_planner.cpp)
