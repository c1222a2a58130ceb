target_sources(vsss_core PRIVATE frame.cpp)
