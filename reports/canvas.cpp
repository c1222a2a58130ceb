// The one file of the module that includes OpenCV (see canvas.h).
#include "reports/canvas.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace vsss::reports {

namespace {

// Sub-pixel coordinates: OpenCV's drawing functions take fixed-point points with this many
// fractional bits.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(Rgb c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

cv::Point fixed(PixelPoint p) {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

int thickness_of(double px) {
  return std::max(1, static_cast<int>(std::lround(px)));
}

std::vector<cv::Point> fixed(const std::vector<PixelPoint>& pts) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  for (const PixelPoint& p : pts) out.push_back(fixed(p));
  return out;
}

int stroke_of(bool bold) {
  return bold ? 2 : 1;
}

// The font scale that makes a capital letter `height_px` tall.
double font_scale(double height_px, bool bold) {
  int base = 0;
  const cv::Size h = cv::getTextSize("H", kFont, 1.0, stroke_of(bold), &base);
  return height_px / static_cast<double>(std::max(1, h.height));
}

}  // namespace

struct Canvas::Impl {
  cv::Mat image;  // CV_8UC3, BGR
};

Canvas::Canvas(int width_px, int height_px, Rgb background)
    : impl_(std::make_unique<Impl>(
          Impl{cv::Mat(std::max(1, height_px), std::max(1, width_px), CV_8UC3, bgr(background))})) {
}
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;
Canvas::~Canvas() = default;

int Canvas::width() const {
  return impl_->image.cols;
}
int Canvas::height() const {
  return impl_->image.rows;
}

Rgb Canvas::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= impl_->image.cols || y >= impl_->image.rows) return {};
  const cv::Vec3b& p = impl_->image.at<cv::Vec3b>(y, x);
  return {p[2], p[1], p[0]};
}

void Canvas::line(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px) {
  cv::line(impl_->image, fixed(a), fixed(b), bgr(colour), thickness_of(thickness_px), cv::LINE_AA,
           kShift);
}

void Canvas::polyline(const std::vector<PixelPoint>& points, bool closed, Rgb colour,
                      double thickness_px) {
  if (points.size() < 2) return;
  const std::vector<std::vector<cv::Point>> pts{fixed(points)};
  cv::polylines(impl_->image, pts, closed, bgr(colour), thickness_of(thickness_px), cv::LINE_AA,
                kShift);
}

void Canvas::fill_polygon(const std::vector<PixelPoint>& points, Rgb colour) {
  if (points.size() < 3) return;
  const std::vector<std::vector<cv::Point>> pts{fixed(points)};
  cv::fillPoly(impl_->image, pts, bgr(colour), cv::LINE_AA, kShift);
}

void Canvas::fill_polygon_alpha(const std::vector<PixelPoint>& points, Rgb colour, double alpha) {
  if (points.size() < 3) return;
  // Only the polygon's bounding box is blended, so many small translucent shapes stay cheap.
  double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const PixelPoint& p : points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const cv::Rect box =
      cv::Rect(
          cv::Point(static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1),
          cv::Point(static_cast<int>(std::ceil(x1)) + 2, static_cast<int>(std::ceil(y1)) + 2)) &
      cv::Rect(0, 0, impl_->image.cols, impl_->image.rows);
  if (box.empty()) return;
  cv::Mat roi = impl_->image(box);
  cv::Mat overlay = roi.clone();
  std::vector<PixelPoint> shifted = points;
  for (PixelPoint& p : shifted) p = {p.x - box.x, p.y - box.y};
  const std::vector<std::vector<cv::Point>> pts{fixed(shifted)};
  cv::fillPoly(overlay, pts, bgr(colour), cv::LINE_AA, kShift);
  cv::addWeighted(overlay, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void Canvas::circle(PixelPoint centre, double radius_px, Rgb colour, double thickness_px) {
  cv::circle(impl_->image, fixed(centre), static_cast<int>(std::lround(radius_px * kScale)),
             bgr(colour), thickness_of(thickness_px), cv::LINE_AA, kShift);
}

void Canvas::fill_circle(PixelPoint centre, double radius_px, Rgb colour) {
  cv::circle(impl_->image, fixed(centre), static_cast<int>(std::lround(radius_px * kScale)),
             bgr(colour), cv::FILLED, cv::LINE_AA, kShift);
}

void Canvas::rectangle(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px) {
  cv::rectangle(impl_->image, fixed(a), fixed(b), bgr(colour), thickness_of(thickness_px),
                cv::LINE_AA, kShift);
}

void Canvas::fill_rectangle(PixelPoint a, PixelPoint b, Rgb colour) {
  const cv::Point p0(static_cast<int>(std::floor(std::min(a.x, b.x))),
                     static_cast<int>(std::floor(std::min(a.y, b.y))));
  const cv::Point p1(static_cast<int>(std::ceil(std::max(a.x, b.x))),
                     static_cast<int>(std::ceil(std::max(a.y, b.y))));
  const cv::Rect r = cv::Rect(p0, p1) & cv::Rect(0, 0, impl_->image.cols, impl_->image.rows);
  if (!r.empty()) impl_->image(r).setTo(bgr(colour));
}

TextSize Canvas::text_size(const std::string& text, double height_px, bool bold) const {
  const double scale = font_scale(height_px, bold);
  int base = 0;
  const cv::Size s = cv::getTextSize(text, kFont, scale, stroke_of(bold), &base);
  return {static_cast<double>(s.width), static_cast<double>(s.height), static_cast<double>(base)};
}

void Canvas::text(PixelPoint anchor, const std::string& text, double height_px, Rgb colour,
                  HAlign h, VAlign v, bool bold) {
  const TextSize s = text_size(text, height_px, bold);
  double x = anchor.x, y = anchor.y;  // becomes the bottom-left of the text's baseline
  if (h == HAlign::Centre) x -= s.width_px / 2.0;
  if (h == HAlign::Right) x -= s.width_px;
  if (v == VAlign::Top) y += s.height_px;
  if (v == VAlign::Middle) y += s.height_px / 2.0;
  cv::putText(impl_->image, text,
              cv::Point(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))), kFont,
              font_scale(height_px, bold), bgr(colour), stroke_of(bold), cv::LINE_AA);
}

void Canvas::vertical_text(PixelPoint centre, const std::string& text, double height_px,
                           Rgb colour) {
  // Drawn as a coverage mask, rotated, then blended: putText cannot rotate.
  const TextSize s = text_size(text, height_px);
  const int pad = 2;
  cv::Mat mask(static_cast<int>(s.height_px + s.baseline_px) + 2 * pad,
               static_cast<int>(s.width_px) + 2 * pad, CV_8UC1, cv::Scalar(0));
  cv::putText(mask, text, cv::Point(pad, pad + static_cast<int>(s.height_px)), kFont,
              font_scale(height_px, false), cv::Scalar(255), 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(mask, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = static_cast<int>(std::lround(centre.x)) - rotated.cols / 2;
  const int y0 = static_cast<int>(std::lround(centre.y)) - rotated.rows / 2;
  cv::Mat& img = impl_->image;
  for (int r = 0; r < rotated.rows; ++r) {
    const int y = y0 + r;
    if (y < 0 || y >= img.rows) continue;
    for (int c = 0; c < rotated.cols; ++c) {
      const int x = x0 + c;
      if (x < 0 || x >= img.cols) continue;
      const double a = rotated.at<std::uint8_t>(r, c) / 255.0;
      if (a <= 0.0) continue;
      cv::Vec3b& px = img.at<cv::Vec3b>(y, x);
      const std::uint8_t target[3] = {colour.b, colour.g, colour.r};
      for (int k = 0; k < 3; ++k)
        px[k] = static_cast<std::uint8_t>(std::lround(px[k] * (1.0 - a) + target[k] * a));
    }
  }
}

void Canvas::write_png(const std::string& path) const {
  // Fastest zlib level: the figures are flat colours and compress well anyway, and the report
  // writes dozens of them.
  const std::vector<int> params{cv::IMWRITE_PNG_COMPRESSION, 1};
  // Encoded in memory, so that the file is a PNG whatever its name says (imwrite would choose by
  // the name, and the commands write PATH.partial before renaming it).
  std::vector<std::uint8_t> png;
  bool ok = false;
  try {
    ok = cv::imencode(".png", impl_->image, png, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path + ": the PNG encoder failed");
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path);
}

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  cv::Size size;
  std::int64_t frames = 0;
};

VideoWriter::VideoWriter(const std::string& path, double fps, int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
  impl_->size = cv::Size(width_px, height_px);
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
  const cv::Mat& img = frame.impl_->image;
  if (img.size() != impl_->size)
    throw std::invalid_argument("video frame of another size than the video's");
  impl_->writer.write(img);
  ++impl_->frames;
}

std::int64_t VideoWriter::frames_written() const {
  return impl_->frames;
}

void VideoWriter::close() {
  if (impl_->writer.isOpened()) impl_->writer.release();
}

}  // namespace vsss::reports
