target_sources(vsss_core PRIVATE frame.cpp synthetic_frames.cpp world_model.cpp)
