include(GoogleTest)

# vsss_add_test(NAME SOURCES a.cpp b.cpp LIBS lib...): one GoogleTest executable whose tests
# CTest lists one by one. Tests run with the source tree as working directory, so they can
# read config/ and tests/data/ by relative path.
function(vsss_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# VSSS_TEST_DIRS (a regular expression, empty = all) limits which test folders are built, for
# working on one module while another is half-written.
set(VSSS_TEST_DIRS "" CACHE STRING "Regular expression of the test folders to build (empty: all)")
file(GLOB_RECURSE vsss_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${vsss_test_dirs})
  # The tests of a module left out (VSSS_SKIP_MODULES, root CMakeLists.txt) are left out too.
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  string(REGEX REPLACE "/.*" "" module "${rel}")
  if(module IN_LIST VSSS_SKIP_MODULES)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND (VSSS_TEST_DIRS STREQUAL "" OR dir MATCHES "${VSSS_TEST_DIRS}"))
    add_subdirectory(${dir})
  endif()
endforeach()
