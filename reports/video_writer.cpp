// The one file of the module that includes OpenCV (see video_writer.h).
#include "reports/video_writer.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace vsss::reports {

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  cv::Size size;
  cv::Mat bgr;  // the frame being encoded, reused
  std::int64_t frames = 0;
};

VideoWriter::VideoWriter(const std::string& path, double fps, int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
  impl_->size = cv::Size(width_px, height_px);
  impl_->bgr = cv::Mat(height_px, width_px, CV_8UC3);
  impl_->writer.open(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                     impl_->size, true);
  if (!impl_->writer.isOpened()) throw std::runtime_error("cannot write the video " + path);
}
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;
VideoWriter::~VideoWriter() {
  if (impl_) close();
}

void VideoWriter::add(const Canvas& frame) {
  const RasterImage img = frame.raster(1.0);
  if (img.width != impl_->size.width || img.height != impl_->size.height)
    throw std::invalid_argument("video frame of another size than the video's");
  // OpenCV's frames are BGR: its converter is vectorised.
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::cvtColor(rgb, impl_->bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(impl_->bgr);
  ++impl_->frames;
}

std::int64_t VideoWriter::frames_written() const {
  return impl_->frames;
}

void VideoWriter::close() {
  if (impl_->writer.isOpened()) impl_->writer.release();
}

}  // namespace vsss::reports
