# Per-match metrics as tables (docs/analysis.md): role swaps, timing budget, behaviour trees,
# planning, play and behaviour quality, from one pass over a match log.
add_library(vsss_analysis STATIC
  match_analysis.cpp
  planning_analysis.cpp
  play_analysis.cpp
  quality_analysis.cpp
  role_analysis.cpp
  table.cpp
  timing_analysis.cpp
  tree_analysis.cpp)
target_link_libraries(vsss_analysis PUBLIC vsss_replay vsss_core PRIVATE fmt::fmt)
vsss_check_module_headers(vsss_analysis)
