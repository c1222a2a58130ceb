# The trace of a tick (docs/architecture.md, contract 3) and the roles it records.
add_library(vsss_trace STATIC role.cpp timing_summary.cpp trace_diff.cpp)
target_link_libraries(vsss_trace PUBLIC vsss_bt vsss_control vsss_geometry PRIVATE fmt::fmt)
vsss_check_module_headers(vsss_trace)
