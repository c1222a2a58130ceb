# What the three programs share, compiled once: option values and the run wrapper. CLI11 (2.1,
# header-only in Debian 12) costs about 9 s a unit at -O2, and every command's unit includes it
# (cli/commands.h): it is parsed once here, precompiled, and the three programs reuse that.
add_library(vsss_cli_common OBJECT option_values.cpp run_app.cpp)
target_link_libraries(vsss_cli_common PUBLIC vsss_core_base vsss_platform CLI11::CLI11 fmt::fmt)
target_precompile_headers(vsss_cli_common PRIVATE <CLI/CLI.hpp>)
# A precompiled header the compiler cannot use is a warning, not a silent slow build.
target_compile_options(vsss_cli_common PUBLIC -Winvalid-pch)
# Most of a command unit's time is the code generation of the CLI11, fmt and JSON inline functions
# it uses, once per unit: the unity build (CMakeLists.txt) emits them once per batch.
function(vsss_cli_program target)
  target_precompile_headers(${target} REUSE_FROM vsss_cli_common)
  set_target_properties(${target} PROPERTIES UNITY_BUILD_BATCH_SIZE 5)
  target_link_libraries(${target} PRIVATE vsss_cli_common)
endfunction()

add_executable(vsss batch_command.cpp bench_command.cpp config_command.cpp drawing_commands.cpp
                    export_command.cpp live_command.cpp main.cpp physics_command.cpp
                    replay_command.cpp simulate_command.cpp simulation.cpp tree_command.cpp
                    view_command.cpp)
vsss_cli_program(vsss)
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
add_executable(vsss-report batch_merge_command.cpp figure_command.cpp report_main.cpp
                           report_command.cpp render_command.cpp)
vsss_cli_program(vsss-report)
target_link_libraries(vsss-report PRIVATE vsss_batch_report vsss_reports vsss_platform CLI11::CLI11
                                          fmt::fmt)
add_dependencies(vsss vsss-report)

# `replay video`, the one command that needs OpenCV (its video encoder), in a program of its own
# (cli/video_main.cpp); vsss hands it over too.
add_executable(vsss-video video_command.cpp video_main.cpp)
vsss_cli_program(vsss-video)
target_link_libraries(vsss-video PRIVATE vsss_reports_video vsss_platform CLI11::CLI11 fmt::fmt)
add_dependencies(vsss vsss-video)
