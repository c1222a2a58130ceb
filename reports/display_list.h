// What a canvas holds: its drawing as plain data, in the canvas's own units, recorded in order.
// Every output (PNG, PDF and SVG; a video's frames) is rendered from the same list, so a figure
// is drawn by one code path whatever it is written as (docs/figures.md).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vsss::reports {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// A position on a canvas, in its units (x to the right, y down).
struct PixelPoint {
  double x = 0.0, y = 0.0;
};

// Where a text's anchor point is on the text's box.
enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Bottom };

struct Stroke {
  Rgb colour;
  double width = 1.0;
  double dash = 0.0;  // the length of a dash (and 0.6 of it the gap); 0: solid
};

// A polyline or polygon, filled and/or stroked.
struct PathOp {
  std::vector<PixelPoint> points;
  bool closed = false;
  std::optional<Rgb> fill;
  double fill_alpha = 1.0;
  std::optional<Stroke> stroke;
  // Rasterised on whole pixels without anti-aliasing: adjacent cells of a heat map leave no seams.
  bool snap_to_pixels = false;
};

struct CircleOp {
  PixelPoint centre;
  double radius = 0.0;
  std::optional<Rgb> fill;
  std::optional<Stroke> stroke;
};

struct TextOp {
  PixelPoint anchor;        // on the baseline; x as `align` says
  std::string text;         // UTF-8
  double font_size = 10.0;  // the em size, in canvas units
  bool bold = false;
  Rgb colour;
  HAlign align = HAlign::Left;
  bool vertical = false;  // turned 90 degrees counter-clockwise about the anchor
};

// Everything up to the matching ClipEnd is clipped to the rectangle.
struct ClipBegin {
  PixelPoint top_left, bottom_right;
};
struct ClipEnd {};

// Names a group of drawing (a robot, the ball), so that an SVG reader finds it by its id.
struct GroupBegin {
  std::string id;
};
struct GroupEnd {};

using DrawOp = std::variant<PathOp, CircleOp, TextOp, ClipBegin, ClipEnd, GroupBegin, GroupEnd>;

// A screen figure's unit is the pixel, 1/96 inch (CSS's, SVG's and cairo's PDF default):
// 0.75 point. A printed figure gives its own (1 for a canvas in points).
inline constexpr double kPointsPerPixel = 0.75;

struct DisplayList {
  double width = 0.0, height = 0.0;
  double points_per_unit = kPointsPerPixel;  // the size of a unit in SVG and PDF
  Rgb background{255, 255, 255};
  std::string font_family;
  std::vector<DrawOp> ops;
};

}  // namespace vsss::reports
