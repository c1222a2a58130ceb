# The world model. Eigen (header only, PRIVATE) for the Kalman filters: only kalman_track.cpp
# includes it.
add_library(vsss_world STATIC delay_estimator.cpp kalman_track.cpp synthetic_frames.cpp
                              wheel_model.cpp world_model.cpp)
target_link_libraries(vsss_world PUBLIC vsss_control vsss_geometry vsss_referee
                                 PRIVATE Eigen3::Eigen)
vsss_check_module_headers(vsss_world)
