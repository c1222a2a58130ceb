target_sources(vsss_core PRIVATE tick_trace.cpp)
