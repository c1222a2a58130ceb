#include "reports/canvas.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "reports/cairo_renderer.h"
#include "reports/png_encoder.h"
#include "reports/svg_writer.h"

namespace vsss::reports {

ImageFormat image_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".svg") return ImageFormat::Svg;
  if (ext == ".pdf") return ImageFormat::Pdf;
  throw std::invalid_argument("'" + path +
                              "': the name must end in .pdf, .svg or .png (the format to write)");
}

Canvas::Canvas(double width, double height, Rgb background, CanvasOptions options)
    : measurer_(std::make_unique<TextMeasurer>(options.font_family)) {
  list_.width = std::max(1.0, width);
  list_.height = std::max(1.0, height);
  list_.points_per_unit = options.points_per_unit;
  list_.background = background;
  list_.font_family = std::move(options.font_family);
  cap_ratio_ = measurer_->cap_ratio();
}
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;
Canvas::~Canvas() = default;

void Canvas::add(DrawOp op) {
  list_.ops.push_back(std::move(op));
  raster_cache_.reset();
}

Rgb Canvas::pixel(int x, int y) const {
  if (!raster_cache_) raster_cache_ = std::make_shared<const RasterImage>(raster(1.0));
  return raster_cache_->at(x, y);
}

void Canvas::line(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px, double dash_px) {
  add(PathOp{{a, b}, false, std::nullopt, 1.0, Stroke{colour, thickness_px, dash_px}, false});
}

void Canvas::polyline(const std::vector<PixelPoint>& points, bool closed, Rgb colour,
                      double thickness_px, double dash_px) {
  if (points.size() < 2) return;
  add(PathOp{points, closed, std::nullopt, 1.0, Stroke{colour, thickness_px, dash_px}, false});
}

void Canvas::fill_polygon(const std::vector<PixelPoint>& points, Rgb colour) {
  if (points.size() < 3) return;
  add(PathOp{points, true, colour, 1.0, std::nullopt, false});
}

void Canvas::fill_polygon_alpha(const std::vector<PixelPoint>& points, Rgb colour, double alpha) {
  if (points.size() < 3) return;
  add(PathOp{points, true, colour, std::clamp(alpha, 0.0, 1.0), std::nullopt, false});
}

void Canvas::circle(PixelPoint centre, double radius_px, Rgb colour, double thickness_px) {
  add(CircleOp{centre, radius_px, std::nullopt, Stroke{colour, thickness_px, 0.0}});
}

void Canvas::fill_circle(PixelPoint centre, double radius_px, Rgb colour) {
  add(CircleOp{centre, radius_px, colour, std::nullopt});
}

void Canvas::rectangle(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px,
                       double dash_px) {
  add(PathOp{{a, {b.x, a.y}, b, {a.x, b.y}},
             true,
             std::nullopt,
             1.0,
             Stroke{colour, thickness_px, dash_px},
             false});
}

void Canvas::fill_rectangle(PixelPoint a, PixelPoint b, Rgb colour) {
  add(PathOp{{a, {b.x, a.y}, b, {a.x, b.y}}, true, colour, 1.0, std::nullopt, true});
}

double Canvas::cap_height(double font_size) const {
  return font_size * cap_ratio_;
}

TextSize Canvas::text_size(const std::string& text, double height_px, bool bold) const {
  const double size = height_px / cap_ratio_;
  const TextMetrics m = measurer_->measure(text, size, bold);
  return {m.advance, height_px, m.descent};
}

void Canvas::text(PixelPoint anchor, const std::string& text, double height_px, Rgb colour,
                  HAlign h, VAlign v, bool bold) {
  if (text.empty()) return;
  double y = anchor.y;  // becomes the baseline
  if (v == VAlign::Top) y += height_px;
  if (v == VAlign::Middle) y += height_px / 2.0;
  add(TextOp{{anchor.x, y}, text, height_px / cap_ratio_, bold, colour, h, false});
}

void Canvas::vertical_text(PixelPoint centre, const std::string& text, double height_px,
                           Rgb colour) {
  if (text.empty()) return;
  // Turned counter-clockwise, the baseline lies right of the centre by half a capital.
  add(TextOp{{centre.x + height_px / 2.0, centre.y},
             text,
             height_px / cap_ratio_,
             false,
             colour,
             HAlign::Centre,
             true});
}

void Canvas::begin_clip(PixelPoint top_left, PixelPoint bottom_right) {
  ++open_clips_;
  add(ClipBegin{top_left, bottom_right});
}

void Canvas::end_clip() {
  if (open_clips_ == 0) throw std::logic_error("Canvas::end_clip without begin_clip");
  --open_clips_;
  add(ClipEnd{});
}

void Canvas::begin_group(const std::string& id) {
  ++open_groups_;
  add(GroupBegin{id});
}

void Canvas::end_group() {
  if (open_groups_ == 0) throw std::logic_error("Canvas::end_group without begin_group");
  --open_groups_;
  add(GroupEnd{});
}

RasterImage Canvas::raster(double pixels_per_unit) const {
  return rasterise(list_, pixels_per_unit);
}

void Canvas::write_png(const std::string& path, double pixels_per_unit) const {
  reports::write_png(rasterise(list_, pixels_per_unit), path);
}

void Canvas::write_svg(const std::string& path) const {
  write_svg_file(list_, path);
}

void Canvas::write_pdf(const std::string& path) const {
  write_pdf_file(list_, path);
}

void Canvas::write(const std::string& path, ImageFormat format, double pixels_per_unit) const {
  switch (format) {
    case ImageFormat::Png: return write_png(path, pixels_per_unit);
    case ImageFormat::Svg: return write_svg(path);
    case ImageFormat::Pdf: return write_pdf(path);
  }
}

}  // namespace vsss::reports
