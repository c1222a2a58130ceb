# Planning (OMPL RRT / RRT-Connect, ball prediction). A library of its own so that OMPL's headers
# reach only rrt_planner.cpp. OMPL's pkg-config file forces -std=c++14 and its CMake config only
# sets variables (OMPL_LIBRARIES also names boost libraries we do not need, and
# OMPL_INCLUDE_DIRS lists /usr/include, which must never become a -isystem directory): take its
# one include directory and link the library by name. OMPL's headers include Eigen.
find_package(ompl QUIET)
find_package(Eigen3 REQUIRED NO_MODULE)
if(NOT OMPL_INCLUDE_DIR)
  set(OMPL_INCLUDE_DIR /usr/include/ompl-1.5)
endif()

add_library(vsss_core_planning STATIC rrt_planner.cpp rrt_seed.cpp free_space.cpp)
target_sources(vsss_core_planning PRIVATE ball_prediction.cpp)
target_include_directories(vsss_core_planning PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(vsss_core_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
# vsss_core for FieldGeometry: a cycle of two static libraries, which CMake links correctly.
target_link_libraries(vsss_core_planning PRIVATE ompl Eigen3::Eigen vsss_core)
target_link_libraries(vsss_core PUBLIC vsss_core_planning)
