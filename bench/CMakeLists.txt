# All Google Benchmark programs link into one binary, vsss_benchmarks (`make bench`).
file(GLOB vsss_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(vsss_benchmarks ${vsss_bench_sources})
target_link_libraries(vsss_benchmarks PRIVATE vsss_core vsss_sim_recording vsss_analysis vsss_view
                                              vsss_platform benchmark::benchmark_main)
