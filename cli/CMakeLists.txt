add_executable(vsss bench_command.cpp main.cpp replay_command.cpp simulate_command.cpp tree_command.cpp)
target_link_libraries(vsss PRIVATE vsss_core vsss_sim vsss_replay CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)

# Subcommands of modules that land one at a time (root CMakeLists.txt): a module's commands are
# compiled in once its library exists; VSSS_HAVE_<MODULE> tells main.cpp to register them.
if(TARGET vsss_reports)
  target_sources(vsss PRIVATE report_command.cpp render_command.cpp)
  target_link_libraries(vsss PRIVATE vsss_reports)
  target_compile_definitions(vsss PRIVATE VSSS_HAVE_REPORTS)
endif()
if(TARGET vsss_live)
  target_sources(vsss PRIVATE live_command.cpp)
  target_link_libraries(vsss PRIVATE vsss_live)
  target_compile_definitions(vsss PRIVATE VSSS_HAVE_LIVE)
endif()
