target_sources(vsss_core PRIVATE frame.cpp kalman_track.cpp synthetic_frames.cpp world_model.cpp)
# Eigen (header only) for the Kalman filters; only kalman_track.cpp includes it.
target_link_libraries(vsss_core PRIVATE Eigen3::Eigen)
