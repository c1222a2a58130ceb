# Delaunay positioning (CGAL). CGAL's headers and its -frounding-math reach only
# delaunay_positioning.cpp, never the rest of the core.
find_package(CGAL REQUIRED)

add_library(vsss_positioning STATIC delaunay_positioning.cpp positioning_file.cpp)
target_link_libraries(vsss_positioning PUBLIC vsss_geometry PRIVATE CGAL::CGAL)
vsss_check_module_headers(vsss_positioning)
# Heavy third-party headers: a unit of their own (cmake/unity_build.cmake).
vsss_own_unit(delaunay_positioning.cpp)
