target_sources(vsss_core PRIVATE field_geometry.cpp)
