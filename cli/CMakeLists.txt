add_executable(vsss batch_command.cpp bench_command.cpp config_command.cpp drawing_commands.cpp
                    export_command.cpp live_command.cpp main.cpp option_values.cpp physics_command.cpp
                    replay_command.cpp run_app.cpp simulate_command.cpp simulation.cpp
                    tree_command.cpp view_command.cpp)
target_link_libraries(vsss PRIVATE vsss_batch vsss_core vsss_sim_recording vsss_replay vsss_live
                                   vsss_platform vsss_version CLI11::CLI11 fmt::fmt
                                   nlohmann_json::nlohmann_json)
# vsss export --mcap.
target_link_libraries(vsss PRIVATE vsss_export)
# vsss view.
target_link_libraries(vsss PRIVATE vsss_view)
# simulate's quality figures: the analysis' builder, fed from the match as it is played.
target_link_libraries(vsss PRIVATE vsss_analysis)

# The drawing commands run in a program of their own, so that OpenCV's libraries load only for
# them (cli/report_main.cpp); vsss hands them over.
add_executable(vsss-report batch_merge_command.cpp figure_command.cpp option_values.cpp report_main.cpp
                           report_command.cpp render_command.cpp run_app.cpp)
target_link_libraries(vsss-report PRIVATE vsss_batch_report vsss_reports vsss_platform CLI11::CLI11
                                          fmt::fmt)
add_dependencies(vsss vsss-report)

# `replay video`, the one command that needs OpenCV (its video encoder), in a program of its own
# (cli/video_main.cpp); vsss hands it over too.
add_executable(vsss-video video_command.cpp video_main.cpp option_values.cpp run_app.cpp)
target_link_libraries(vsss-video PRIVATE vsss_reports_video vsss_platform CLI11::CLI11 fmt::fmt)
add_dependencies(vsss vsss-video)
