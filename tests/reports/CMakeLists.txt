# The reports: figures are valid PNGs of the expected size, index.html lists every file, single
# frames and trees render, the video has the expected frame count. OpenCV decodes what the
# module wrote (cv::imread, cv::VideoCapture), independently of how it was written.
find_package(VsssOpenCV REQUIRED)
vsss_add_test(test_reports
  SOURCES
    charts_test.cpp
    field_render_test.cpp
    figure_test.cpp
    report_test.cpp
    tree_figure_test.cpp
    video_test.cpp
  LIBS vsss_reports vsss_reports_video vsss_sim_recording fmt::fmt VsssOpenCV::OpenCV pugixml::pugixml)
