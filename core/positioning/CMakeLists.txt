# Delaunay positioning (CGAL). A library of its own so that CGAL's headers and its
# -frounding-math reach only delaunay_positioning.cpp, never the rest of the core.
find_package(CGAL REQUIRED)

add_library(vsss_core_positioning STATIC delaunay_positioning.cpp positioning_file.cpp)
target_include_directories(vsss_core_positioning PUBLIC ${CMAKE_SOURCE_DIR})
# vsss_core for FieldGeometry: a cycle of two static libraries, which CMake links correctly.
target_link_libraries(vsss_core_positioning PRIVATE CGAL::CGAL vsss_core)
target_link_libraries(vsss_core PUBLIC vsss_core_positioning)
