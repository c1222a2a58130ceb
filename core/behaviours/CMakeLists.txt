# The leaves of the role trees (the source design's behaviours) and what they see.
add_library(vsss_behaviours STATIC assistant_behaviours.cpp behaviours.cpp conditions.cpp
                                   goalkeeper_behaviours.cpp main_behaviours.cpp progress_monitor.cpp
                                   recovery_behaviours.cpp robot_context.cpp)
target_link_libraries(vsss_behaviours PUBLIC vsss_bt vsss_clock vsss_control vsss_planning
                                             vsss_positioning vsss_trace vsss_world)
vsss_check_module_headers(vsss_behaviours)
