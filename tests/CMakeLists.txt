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

# Every test folder, in the order of the modules they test.
foreach(dir
    core/bt core/control core/determinism core/geometry core/planning core/positioning core/team
    core/world
    sim/physics sim/referee sim/match
    replay/log replay/replay replay/step
    analysis reports
    live/codec live/loop live/feeder
    cli build)
  add_subdirectory(${dir})
endforeach()
