# The strategy core: depends on nothing of the project and does no I/O besides reading its
# configuration. Modules with a heavy dependency (OMPL, CGAL) are libraries of their own, so
# that dependency's headers and flags reach only its one .cpp.
add_library(vsss_core STATIC)
target_include_directories(vsss_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(vsss_core PUBLIC vsss_version PRIVATE nlohmann_json::nlohmann_json)

# Every module folder that exists is built; a folder adds its sources in its own CMakeLists.txt.
foreach(module geometry world referee bt trace control planning positioning behaviours coach team)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
