target_sources(vsss_core PRIVATE coach.cpp)
