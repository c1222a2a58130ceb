add_executable(vsss bench_command.cpp main.cpp physics_command.cpp replay_command.cpp run_app.cpp
                    simulate_command.cpp tree_command.cpp)
target_link_libraries(vsss PRIVATE vsss_core vsss_sim vsss_replay CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)

# Subcommands of modules that land one at a time (root CMakeLists.txt): a module's commands are
# compiled in once its library exists; VSSS_HAVE_<MODULE> tells main.cpp to register them.
if(TARGET vsss_reports)
  # The drawing commands run in a program of their own, so that OpenCV's libraries load only for
  # them (cli/report_main.cpp); vsss hands them over.
  add_executable(vsss-report report_main.cpp report_command.cpp render_command.cpp run_app.cpp)
  target_link_libraries(vsss-report PRIVATE vsss_reports CLI11::CLI11 fmt::fmt)
  target_sources(vsss PRIVATE drawing_commands.cpp)
  target_compile_definitions(vsss PRIVATE VSSS_HAVE_REPORTS)
  add_dependencies(vsss vsss-report)
endif()
if(TARGET vsss_live)
  target_sources(vsss PRIVATE live_command.cpp)
  target_link_libraries(vsss PRIVATE vsss_live)
  target_compile_definitions(vsss PRIVATE VSSS_HAVE_LIVE)
endif()
