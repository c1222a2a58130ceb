# What depends on the machine rather than on the strategy: the time-stamp-counter clock.
add_library(vsss_platform STATIC tsc_clock.cpp)
target_link_libraries(vsss_platform PUBLIC vsss_clock)
vsss_check_module_headers(vsss_platform)
