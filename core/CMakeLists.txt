# The strategy core (docs/architecture.md): one library per folder, linked in the downward order
# of the dependency graph the architecture document draws. Dependencies that are implementation
# details (pugixml, nlohmann_json, fmt, OMPL, CGAL, Eigen) are PRIVATE: they reach only the .cpp
# files that include them, and cmake/header_check.cmake fails the build if a public header of a
# module starts to include one. core depends on nothing of the project and does no I/O besides
# reading its configuration.

# core/config_error.h: the error type every configuration reader throws; core/saturating.h:
# overflow-free integer sums for values read from outside.
add_library(vsss_core_base INTERFACE)
target_include_directories(vsss_core_base INTERFACE ${CMAKE_SOURCE_DIR})

add_subdirectory(geometry)
add_subdirectory(clock)
add_subdirectory(referee)
add_subdirectory(world)
add_subdirectory(bt)
add_subdirectory(control)
add_subdirectory(trace)
add_subdirectory(planning)
add_subdirectory(positioning)
add_subdirectory(behaviours)
add_subdirectory(coach)
add_subdirectory(team)

# The whole core, for the modules above it (sim, replay, live, ...).
add_library(vsss_core INTERFACE)
target_link_libraries(vsss_core INTERFACE vsss_team)

vsss_check_headers(vsss_core_base ${CMAKE_CURRENT_SOURCE_DIR}/config_error.h
                   ${CMAKE_CURRENT_SOURCE_DIR}/saturating.h)
