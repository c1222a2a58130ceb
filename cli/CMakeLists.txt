add_executable(vsss main.cpp)
target_link_libraries(vsss PRIVATE vsss_core CLI11::CLI11 fmt::fmt)
