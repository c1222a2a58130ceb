cmake_minimum_required(VERSION 3.25)
project(vsss_workbench VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism: no fused multiply-add contraction, so the same inputs give the same bits
# whatever the optimiser decides (the habit Box2D's determinism tests rely on).
add_compile_options(-Wall -Wextra -ffp-contract=off)

find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Eigen3 REQUIRED)

include(cmake/version.cmake)

enable_testing()

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(replay)
# Modules that land one at a time: each is built once its folder has a CMakeLists.txt, and the
# `vsss` command picks up its subcommands when its library target exists (cli/CMakeLists.txt).
# VSSS_SKIP_MODULES (a list) leaves some out, for working beside one that is half-written.
set(VSSS_SKIP_MODULES "" CACHE STRING "Modules not to build (a ;-list of analysis, reports, live)")
foreach(module analysis reports live)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST VSSS_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(cli)
add_subdirectory(tests)
add_subdirectory(bench)
