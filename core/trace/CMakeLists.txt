target_sources(vsss_core PRIVATE clock.cpp tick_trace.cpp timing_summary.cpp trace_diff.cpp)
