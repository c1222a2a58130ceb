# Figures, CSV tables and the per-match report (docs/reports.md). cairo's and fontconfig's headers
# appear only in cairo_renderer.cpp, OpenCV's only in video_writer.cpp (vsss_reports_video) and
# Graphviz's only in graphviz_renderer.cpp; the rest of the module draws through their small
# interfaces.
find_package(VsssOpenCV REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)

add_library(vsss_reports STATIC
  ball_heat_map_figure.cpp
  cairo_renderer.cpp
  canvas.cpp
  chart.cpp
  field_layers.cpp
  field_renderer.cpp
  field_scene_builder.cpp
  figure.cpp
  figure_palette.cpp
  frame_renderer.cpp
  graphviz_renderer.cpp
  html_index.cpp
  legend.cpp
  palette.cpp
  png_encoder.cpp
  quality_figure.cpp
  report.cpp
  role_timeline_figure.cpp
  svg_writer.cpp
  tick_time_histogram_figure.cpp
  timing_breakdown_figure.cpp
  trajectories_figure.cpp
  tree_at_frame_figure.cpp
  tree_drawing.cpp
  tree_stats_figure.cpp)
target_link_libraries(vsss_reports
  PUBLIC vsss_analysis vsss_replay
  PRIVATE fmt::fmt PkgConfig::GVC PkgConfig::CAIRO PkgConfig::FONTCONFIG ZLIB::ZLIB)
vsss_check_module_headers(vsss_reports)

# The match video: the only user of OpenCV (its video encoder), a library of its own so that only
# the program that writes videos loads OpenCV's 240-odd shared libraries (cli/video_main.cpp).
add_library(vsss_reports_video STATIC match_video.cpp video_writer.cpp)
target_link_libraries(vsss_reports_video PUBLIC vsss_reports PRIVATE fmt::fmt VsssOpenCV::OpenCV)
# Heavy third-party headers: a unit of their own (cmake/unity_build.cmake).
vsss_own_unit(graphviz_renderer.cpp cairo_renderer.cpp video_writer.cpp)
