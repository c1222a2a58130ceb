# Several sources per compiler run (CMake's unity build): the headers a module's sources share
# (the standard library, JSON, fmt, SQLite, the project's own) are parsed, and their inline code
# generated, once per batch rather than once per file. A cold Release build of the normal tree
# on two cores took 13.0 min file by file and 9.0 min so (docs/testing.md); CI's make test builds
# two trees. -DVSSS_UNITY_BUILD=OFF builds file by file; the sources keep their file-local names
# distinct so that either way, and any batch size, compiles (-DVSSS_UNITY_BATCH_SIZE=0 puts all
# of a module's sources in one unit, the strictest check).
option(VSSS_UNITY_BUILD "Compile each module's sources a few at a time (CMake's unity build)" ON)
set(VSSS_UNITY_BATCH_SIZE 6 CACHE STRING "Sources per unit in the unity build (0: all of a module's)")
set(CMAKE_UNITY_BUILD ${VSSS_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE ${VSSS_UNITY_BATCH_SIZE})

# A source that includes a heavy third-party header (CGAL, OMPL, Box2D, protobuf, OpenCV, cairo,
# Graphviz) stays a unit of its own: that header is parsed in that one unit only, as
# docs/architecture.md asks, and its macros and names never meet another source.
function(vsss_own_unit)
  set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endfunction()

# GCC warns of a class whose members have file-local types when it is defined outside the main
# file, for fear of a header giving it two definitions; in a unity unit every source is such a
# file, though each is compiled once. The warning has nothing to find there.
if(VSSS_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-subobject-linkage)
endif()
