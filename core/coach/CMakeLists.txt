# The Coach; it weighs the main's approach with the behaviours' aim (conditions.h).
add_library(vsss_coach STATIC coach.cpp)
target_link_libraries(vsss_coach PUBLIC vsss_trace vsss_world PRIVATE vsss_behaviours fmt::fmt)
vsss_check_module_headers(vsss_coach)
