# What depends on the machine rather than on the strategy: the time-stamp-counter clock, and how
# outputs are put on the file system without destroying what is there (POSIX file types, rename).
add_library(vsss_platform STATIC output_path.cpp staged_output_directory.cpp
                                 staged_output_file.cpp tsc_clock.cpp)
target_link_libraries(vsss_platform PUBLIC vsss_clock)
vsss_check_module_headers(vsss_platform)
