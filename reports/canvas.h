// The drawing surface of every figure, field frame and video frame: the few primitives they need,
// in the canvas's units (pixels or points; x to the right, y down, fractional positions allowed).
// A canvas records what is drawn (display_list.h) and renders it on demand with cairo: as PNG at
// any resolution, as PDF, and as SVG with text kept as text (svg_writer.h). cairo stays inside
// cairo_renderer.cpp, so the rest of the module (and its build) never sees it.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "reports/display_list.h"
#include "reports/raster_image.h"

namespace vsss::reports {

struct TextSize {
  double width_px = 0.0;
  double height_px = 0.0;    // above the baseline (a capital letter's height)
  double baseline_px = 0.0;  // below it (descenders)
};

enum class ImageFormat { Png, Svg, Pdf };
// The format a file name's extension names (.png, .svg, .pdf, any case); throws
// std::invalid_argument naming the name otherwise.
ImageFormat image_format_of(const std::string& path);

struct CanvasOptions {
  double points_per_unit = kPointsPerPixel;
  // A fontconfig family name; "DejaVu Sans" is Debian's default sans-serif (fonts-dejavu-core).
  std::string font_family = "DejaVu Sans";
};

class TextMeasurer;

class Canvas {
 public:
  Canvas(double width, double height, Rgb background = {255, 255, 255}, CanvasOptions options = {});
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  ~Canvas();

  double width() const { return list_.width; }
  double height() const { return list_.height; }
  const DisplayList& display_list() const { return list_; }
  // The colour at a pixel of the canvas rendered at one pixel a unit (tests and figure checks);
  // black outside the canvas.
  Rgb pixel(int x, int y) const;

  void line(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px = 1.0,
            double dash_px = 0.0);
  void polyline(const std::vector<PixelPoint>& points, bool closed, Rgb colour,
                double thickness_px = 1.0, double dash_px = 0.0);
  void fill_polygon(const std::vector<PixelPoint>& points, Rgb colour);
  // Blends `colour` over what is there with weight `alpha` (0 transparent, 1 opaque).
  void fill_polygon_alpha(const std::vector<PixelPoint>& points, Rgb colour, double alpha);
  void circle(PixelPoint centre, double radius_px, Rgb colour, double thickness_px = 1.0);
  void fill_circle(PixelPoint centre, double radius_px, Rgb colour);
  void rectangle(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px = 1.0,
                 double dash_px = 0.0);
  // Whole pixels from floor(a) to ceil(b) in a raster: adjacent cells of a heat map leave no seams.
  void fill_rectangle(PixelPoint a, PixelPoint b, Rgb colour);

  // Text in the canvas's font; `height_px` is the height of a capital letter.
  TextSize text_size(const std::string& text, double height_px, bool bold = false) const;
  void text(PixelPoint anchor, const std::string& text, double height_px, Rgb colour,
            HAlign h = HAlign::Left, VAlign v = VAlign::Bottom, bool bold = false);
  // Rotated by 90 degrees counter-clockwise (reads bottom to top), centred on `centre`: the
  // label of a vertical axis.
  void vertical_text(PixelPoint centre, const std::string& text, double height_px, Rgb colour);
  // The capital letter's height of text set at `font_size` (an em, in canvas units): figures
  // sized in points give their font size this way.
  double cap_height(double font_size) const;

  // What is drawn between the two calls is clipped to the rectangle.
  void begin_clip(PixelPoint top_left, PixelPoint bottom_right);
  void end_clip();
  // Names what is drawn between the two calls (an SVG group with this id).
  void begin_group(const std::string& id);
  void end_group();

  // The canvas at `pixels_per_unit` (a PNG at D dpi of a canvas in points: D / 72).
  RasterImage raster(double pixels_per_unit = 1.0) const;
  // Throw std::runtime_error naming the path when the file cannot be written.
  void write_png(const std::string& path, double pixels_per_unit = 1.0) const;
  void write_svg(const std::string& path) const;
  void write_pdf(const std::string& path) const;
  void write(const std::string& path, ImageFormat format, double pixels_per_unit = 1.0) const;

 private:
  void add(DrawOp op);
  DisplayList list_;
  std::unique_ptr<TextMeasurer> measurer_;
  double cap_ratio_ = 0.73;  // the font's capital height over its em size, measured
  int open_clips_ = 0, open_groups_ = 0;
  // The raster at one pixel a unit, kept for pixel() until something more is drawn.
  mutable std::shared_ptr<const RasterImage> raster_cache_;
};

}  // namespace vsss::reports
