# All Google Benchmark programs link into one binary, vsss_benchmarks (`make bench`).
file(GLOB vsss_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(vsss_benchmarks ${vsss_bench_sources})
target_link_libraries(vsss_benchmarks PRIVATE vsss_core vsss_sim benchmark::benchmark_main)
foreach(module vsss_replay vsss_analysis)
  if(TARGET ${module})
    target_link_libraries(vsss_benchmarks PRIVATE ${module})
  endif()
endforeach()
