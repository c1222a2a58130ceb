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

# make test's second build (build-asan, docs/testing.md): AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer, plus float-cast-overflow, which GCC's -fsanitize=undefined leaves out
# although NaN and huge doubles reach integer conversions. Any finding stops the process
# (-fno-sanitize-recover). -O1 -g1 whatever the build type: ASan's usual level, quicker to build
# than -O3, and line tables for the reports' stack traces at a fraction of -g's cost.
option(VSSS_SANITIZE "Build with ASan + UBSan for the test suite (make test's build-asan)" OFF)
if(VSSS_SANITIZE)
  set(vsss_sanitizers -fsanitize=address,undefined,float-cast-overflow)
  add_compile_options(${vsss_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  # GCC 12 warns of uninitialised std::function members inside libstdc++'s <regex> when it
  # instruments for ASan at -O1, a false positive (GCC bug 105616); the normal build keeps it.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(${vsss_sanitizers})
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)  # Find modules of our own
include(cmake/sanitizers.cmake)

# make fuzz's build (build-fuzz, docs/fuzzing.md): clang's libFuzzer with ASan and UBSan. Only
# the fuzz targets and the libraries they link are built there: no program, test or benchmark.
option(VSSS_FUZZ "Build only the libFuzzer targets, with clang (make fuzz's build-fuzz)" OFF)
if(VSSS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR VSSS_SANITIZE)
    message(FATAL_ERROR "VSSS_FUZZ needs clang (CXX=clang++) and excludes VSSS_SANITIZE")
  endif()
  set(vsss_fuzz_sanitizers -fsanitize=address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=fuzzer-no-link ${vsss_fuzz_sanitizers} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(${vsss_fuzz_sanitizers})
endif()

include(cmake/unity_build.cmake)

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

include(cmake/header_check.cmake)

# The modules, in the order of the dependency graph (docs/architecture.md): each only links
# what comes before it.
add_subdirectory(core)
add_subdirectory(platform)
add_subdirectory(replay)
if(VSSS_FUZZ)
  # What the fuzz targets link (core, replay, live, view) and the targets: nothing else.
  add_subdirectory(live)
  add_subdirectory(view)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(export)
add_subdirectory(view)
add_subdirectory(reports)
add_subdirectory(live)
add_subdirectory(batch)
add_subdirectory(cli)
add_subdirectory(tests)
add_subdirectory(fuzz)
# Benchmarks time code, which is meaningless under the sanitizers: not built there.
if(NOT VSSS_SANITIZE)
  add_subdirectory(bench)
endif()
if(VSSS_SANITIZE)
  vsss_sanitize_programs(${CMAKE_SOURCE_DIR})
endif()
