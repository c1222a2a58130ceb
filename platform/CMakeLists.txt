# What depends on the machine rather than on the strategy: the time-stamp-counter clock, and how
# outputs are put on the file system without destroying what is there (POSIX file types, rename),
# and taken away again when the program is interrupted.
add_library(vsss_platform STATIC output_path.cpp staged_output_directory.cpp
                                 staged_output_file.cpp termination_cleanup.cpp tsc_clock.cpp)
target_link_libraries(vsss_platform PUBLIC vsss_clock Threads::Threads)
vsss_check_module_headers(vsss_platform)
