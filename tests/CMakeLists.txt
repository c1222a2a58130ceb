include(GoogleTest)

# The test drivers are compiled without optimisation, in both builds: the code under test is the
# libraries', built as shipped (-O3, or -O1 under the sanitizers), and a test's own code runs for
# microseconds, while optimising it took 40 % of the suite's build (docs/testing.md). -O0 also
# lets the sanitizers see the test code as written.
add_compile_options(-O0)

# vsss_add_test(NAME SOURCES a.cpp b.cpp LIBS lib...): one GoogleTest executable whose tests
# CTest lists one by one. Tests run with the source tree as working directory, so they can
# read config/ and tests/data/ by relative path.
function(vsss_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # A few test files per translation unit, as the modules' sources (CMakeLists.txt, unity build):
  # GoogleTest's headers and the project's are parsed once for them, not once each.
  set_target_properties(${name} PROPERTIES UNITY_BUILD_BATCH_SIZE 4)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  vsss_sanitize_discovered_tests(${name})
endfunction()

# The sanitizer build (VSSS_SANITIZE) checks after the last test that no program reported
# anything (cmake/sanitizers.cmake).
if(VSSS_SANITIZE)
  vsss_add_sanitizer_finding_check()
endif()

# Every test folder, in the order of the modules they test.
set(vsss_test_dirs
    core/bt core/control core/determinism core/geometry core/planning core/positioning core/team
    core/world
    platform
    sim/physics sim/calibration sim/referee sim/match sim/univector
    replay/log replay/replay replay/step
    analysis export mcap view viewer reports
    live/codec live/loop live/feeder
    batch
    cli build sanitizers)
foreach(dir ${vsss_test_dirs})
  add_subdirectory(${dir})
endforeach()
# A test folder missing from the list above would be silently left out: refuse to configure.
file(GLOB_RECURSE vsss_test_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${vsss_test_lists})
  get_filename_component(dir ${list} DIRECTORY)
  if(NOT dir IN_LIST vsss_test_dirs)
    message(FATAL_ERROR "tests/${dir} has a CMakeLists.txt but is not listed in tests/CMakeLists.txt")
  endif()
endforeach()
