# Generates vsss_version.cpp at every build (not only at configure time), so `vsss --version`
# names the commit that was really built; the file is rewritten only when its text changes.
set(VSSS_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/vsss_version.cpp)
add_custom_target(vsss_version_gen
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${VSSS_VERSION_CPP}
          -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${VSSS_VERSION_CPP}
  COMMENT "Stamping the git commit")
add_library(vsss_version STATIC ${VSSS_VERSION_CPP})
add_dependencies(vsss_version vsss_version_gen)
target_include_directories(vsss_version PUBLIC ${CMAKE_SOURCE_DIR})
