target_sources(vsss_core PRIVATE differential_drive.cpp)
