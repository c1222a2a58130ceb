// A raster drawing surface for the report's figures, field frames and videos: the few drawing
// primitives they need, in pixels (x to the right, y down, sub-pixel positions allowed), with
// anti-aliasing, and PNG and MJPEG output. OpenCV stays inside canvas.cpp, so the rest of the
// module (and its build) never sees it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vsss::reports {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct PixelPoint {
  double x = 0.0, y = 0.0;
};

struct TextSize {
  double width_px = 0.0;
  double height_px = 0.0;    // above the baseline
  double baseline_px = 0.0;  // below it (descenders)
};

// Where a text's anchor point is on the text's box.
enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Bottom };

class Canvas {
 public:
  Canvas(int width_px, int height_px, Rgb background = {255, 255, 255});
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  ~Canvas();

  int width() const;
  int height() const;
  // The colour at a pixel (tests and figure checks); black outside the canvas.
  Rgb pixel(int x, int y) const;

  void line(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px = 1.0);
  void polyline(const std::vector<PixelPoint>& points, bool closed, Rgb colour,
                double thickness_px = 1.0);
  void fill_polygon(const std::vector<PixelPoint>& points, Rgb colour);
  // Blends `colour` over what is there with weight `alpha` (0 transparent, 1 opaque).
  void fill_polygon_alpha(const std::vector<PixelPoint>& points, Rgb colour, double alpha);
  void circle(PixelPoint centre, double radius_px, Rgb colour, double thickness_px = 1.0);
  void fill_circle(PixelPoint centre, double radius_px, Rgb colour);
  void rectangle(PixelPoint a, PixelPoint b, Rgb colour, double thickness_px = 1.0);
  // Whole pixels from floor(a) to ceil(b): adjacent cells of a heat map leave no seams.
  void fill_rectangle(PixelPoint a, PixelPoint b, Rgb colour);

  // Text in a sans-serif face; `height_px` is the height of a capital letter.
  TextSize text_size(const std::string& text, double height_px, bool bold = false) const;
  void text(PixelPoint anchor, const std::string& text, double height_px, Rgb colour,
            HAlign h = HAlign::Left, VAlign v = VAlign::Bottom, bool bold = false);
  // Rotated by 90 degrees counter-clockwise (reads bottom to top), centred on `centre`: the
  // label of a vertical axis.
  void vertical_text(PixelPoint centre, const std::string& text, double height_px, Rgb colour);

  // Throws std::runtime_error naming the path when the file cannot be written.
  void write_png(const std::string& path) const;

 private:
  friend class VideoWriter;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Canvases of one size appended as the frames of a Motion-JPEG AVI (OpenCV's built-in encoder,
// which needs no codec on the machine).
class VideoWriter {
 public:
  // Throws std::runtime_error naming the path when the file cannot be opened for writing.
  VideoWriter(const std::string& path, double fps, int width_px, int height_px);
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  ~VideoWriter();

  // Throws std::invalid_argument when the canvas is not the size given at construction.
  void add(const Canvas& frame);
  std::int64_t frames_written() const;
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::reports
