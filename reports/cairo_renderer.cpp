// The one file of the module that includes cairo (see cairo_renderer.h).
#include "reports/cairo_renderer.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace vsss::reports {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct FaceDeleter {
  void operator()(cairo_font_face_t* f) const { cairo_font_face_destroy(f); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;
using FacePtr = std::unique_ptr<cairo_font_face_t, FaceDeleter>;

// The regular and bold faces of a family, made once per rendering.
struct Faces {
  FacePtr regular, bold;
  explicit Faces(const std::string& family)
      : regular(cairo_toy_font_face_create(family.c_str(), CAIRO_FONT_SLANT_NORMAL,
                                           CAIRO_FONT_WEIGHT_NORMAL)),
        bold(cairo_toy_font_face_create(family.c_str(), CAIRO_FONT_SLANT_NORMAL,
                                        CAIRO_FONT_WEIGHT_BOLD)) {}
  void select(cairo_t* cr, bool b, double size) const {
    cairo_set_font_face(cr, b ? bold.get() : regular.get());
    cairo_set_font_size(cr, size);
  }
};

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, alpha);
}

void set_stroke(cairo_t* cr, const Stroke& s) {
  set_colour(cr, s.colour);
  cairo_set_line_width(cr, s.width);
  // Round ends and joins: a thick path's corners and a short segment look like a pen's.
  cairo_set_line_cap(cr, s.dash > 0.0 ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (s.dash > 0.0) {
    const double pattern[2] = {s.dash, s.dash * 0.6};
    cairo_set_dash(cr, pattern, 2, 0.0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
}

void fill_and_stroke(cairo_t* cr, const std::optional<Rgb>& fill, double alpha,
                     const std::optional<Stroke>& stroke) {
  if (fill) {
    set_colour(cr, *fill, alpha);
    if (stroke)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (stroke) {
    set_stroke(cr, *stroke);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

double align_factor(HAlign a) {
  return a == HAlign::Left ? 0.0 : a == HAlign::Centre ? 0.5 : 1.0;
}

struct Painter {
  cairo_t* cr;
  double scale;  // device units per canvas unit
  bool raster;   // whole-pixel snapping applies
  const Faces& faces;

  void operator()(const PathOp& p) const {
    if (p.points.size() < 2 || (p.fill && !p.stroke && p.points.size() < 3)) return;
    if (p.snap_to_pixels && raster && p.fill && !p.stroke) return snapped(p);
    cairo_move_to(cr, p.points[0].x, p.points[0].y);
    for (std::size_t i = 1; i < p.points.size(); ++i)
      cairo_line_to(cr, p.points[i].x, p.points[i].y);
    if (p.closed || p.fill) cairo_close_path(cr);
    fill_and_stroke(cr, p.fill, p.fill_alpha, p.stroke);
  }
  // The bounding box on whole device pixels, without anti-aliasing.
  void snapped(const PathOp& p) const {
    double x0 = p.points[0].x, x1 = x0, y0 = p.points[0].y, y1 = y0;
    for (const PixelPoint& q : p.points) {
      x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y),
      y1 = std::max(y1, q.y);
    }
    cairo_save(cr);
    cairo_identity_matrix(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    const double l = std::floor(x0 * scale), t = std::floor(y0 * scale);
    cairo_rectangle(cr, l, t, std::ceil(x1 * scale) - l, std::ceil(y1 * scale) - t);
    set_colour(cr, *p.fill, p.fill_alpha);
    cairo_fill(cr);
    cairo_restore(cr);
  }
  void operator()(const CircleOp& c) const {
    cairo_new_sub_path(cr);
    cairo_arc(cr, c.centre.x, c.centre.y, c.radius, 0.0, 2.0 * std::numbers::pi);
    fill_and_stroke(cr, c.fill, 1.0, c.stroke);
  }
  void operator()(const TextOp& t) const {
    faces.select(cr, t.bold, t.font_size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, t.text.c_str(), &e);
    cairo_save(cr);
    cairo_translate(cr, t.anchor.x, t.anchor.y);
    if (t.vertical) cairo_rotate(cr, -std::numbers::pi / 2.0);
    cairo_move_to(cr, -e.x_advance * align_factor(t.align), 0.0);
    set_colour(cr, t.colour);
    cairo_show_text(cr, t.text.c_str());
    cairo_new_path(cr);
    cairo_restore(cr);
  }
  void operator()(const ClipBegin& c) const {
    cairo_save(cr);
    cairo_rectangle(cr, c.top_left.x, c.top_left.y, c.bottom_right.x - c.top_left.x,
                    c.bottom_right.y - c.top_left.y);
    cairo_clip(cr);
  }
  void operator()(const ClipEnd&) const { cairo_restore(cr); }
  void operator()(const GroupBegin&) const {}
  void operator()(const GroupEnd&) const {}
};

void paint(cairo_t* cr, const DisplayList& list, double scale, bool raster) {
  const Faces faces(list.font_family);
  cairo_scale(cr, scale, scale);
  set_colour(cr, list.background);
  cairo_rectangle(cr, 0.0, 0.0, list.width, list.height);
  cairo_fill(cr);
  const Painter painter{cr, scale, raster, faces};
  for (const DrawOp& op : list.ops) std::visit(painter, op);
}

int device_size(double units, double scale) {
  return std::max(1, static_cast<int>(std::lround(units * scale)));
}

SurfacePtr raster_surface(const DisplayList& list, double pixels_per_unit) {
  if (!(pixels_per_unit > 0.0) || !std::isfinite(pixels_per_unit))
    throw std::invalid_argument("the resolution must be a positive number");
  const int w = device_size(list.width, pixels_per_unit),
            h = device_size(list.height, pixels_per_unit);
  // 100 million pixels are 0.7 GB with the RGB copy: past that, a resolution typed by mistake.
  constexpr double kMaxPixels = 1e8;
  if (static_cast<double>(w) * static_cast<double>(h) > kMaxPixels)
    throw std::invalid_argument(
        "an image of " + std::to_string(w) + " x " + std::to_string(h) +
        " pixels is too large (at most 100 million): lower the resolution (--dpi) or the size");
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot make an image: ") +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  const ContextPtr cr(cairo_create(surface.get()));
  paint(cr.get(), list, pixels_per_unit, true);
  cairo_surface_flush(surface.get());
  return surface;
}

}  // namespace

struct TextMeasurer::Impl {
  SurfacePtr surface;
  ContextPtr cr;
  Faces faces;
  double cap_ratio = 0.73;
};

TextMeasurer::TextMeasurer(const std::string& family) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  ContextPtr cr(cairo_create(surface.get()));
  impl_ = std::make_unique<Impl>(Impl{std::move(surface), std::move(cr), Faces(family), 0.73});
  impl_->faces.select(impl_->cr.get(), false, 100.0);
  cairo_text_extents_t e;
  cairo_text_extents(impl_->cr.get(), "H", &e);
  if (e.height > 0.0) impl_->cap_ratio = e.height / 100.0;
}
TextMeasurer::~TextMeasurer() = default;

namespace {

struct PatternDeleter {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using PatternPtr = std::unique_ptr<FcPattern, PatternDeleter>;

PatternPtr family_pattern(const std::string& family) {
  PatternPtr p(FcPatternCreate());
  FcPatternAddString(p.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  return p;
}

}  // namespace

std::string unavailable_font_family(const std::string& family) {
  std::string lower = family;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* generic :
       {"sans-serif", "sans", "serif", "monospace", "mono", "cursive", "fantasy", "system-ui"})
    if (lower == generic) return "";
  // Fonts of that family (fontconfig compares family names ignoring case and spaces).
  const PatternPtr wanted = family_pattern(family);
  std::unique_ptr<FcObjectSet, decltype(&FcObjectSetDestroy)> fields(
      FcObjectSetBuild(FC_FAMILY, nullptr), &FcObjectSetDestroy);
  std::unique_ptr<FcFontSet, decltype(&FcFontSetDestroy)> fonts(
      FcFontList(nullptr, wanted.get(), fields.get()), &FcFontSetDestroy);
  if (fonts && fonts->nfont > 0) return "";
  // What fontconfig would set the text in instead.
  const PatternPtr asked = family_pattern(family);
  FcConfigSubstitute(nullptr, asked.get(), FcMatchPattern);
  FcDefaultSubstitute(asked.get());
  FcResult result = FcResultNoMatch;
  const PatternPtr match(FcFontMatch(nullptr, asked.get(), &result));
  FcChar8* used = nullptr;
  const std::string instead =
      match && FcPatternGetString(match.get(), FC_FAMILY, 0, &used) == FcResultMatch
          ? std::string(reinterpret_cast<const char*>(used))
          : std::string("another family");
  return "'" + family + "' is not a font family installed here (fontconfig would set the text in " +
         instead + "; `fc-list : family` lists the installed ones)";
}

TextMetrics TextMeasurer::measure(const std::string& text, double font_size, bool bold) const {
  cairo_t* cr = impl_->cr.get();
  impl_->faces.select(cr, bold, font_size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  return {e.x_advance, f.ascent, f.descent};
}

double TextMeasurer::cap_ratio() const {
  return impl_->cap_ratio;
}

RasterImage rasterise(const DisplayList& list, double pixels_per_unit) {
  const SurfacePtr surface = raster_surface(list, pixels_per_unit);
  RasterImage out;
  out.width = cairo_image_surface_get_width(surface.get());
  out.height = cairo_image_surface_get_height(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  std::size_t k = 0;
  for (int y = 0; y < out.height; ++y) {
    // RGB24: a native-endian 32-bit word per pixel, 0x00RRGGBB.
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < out.width; ++x) {
      const std::uint32_t p = row[x];
      out.rgb[k++] = static_cast<std::uint8_t>(p >> 16);
      out.rgb[k++] = static_cast<std::uint8_t>(p >> 8);
      out.rgb[k++] = static_cast<std::uint8_t>(p);
    }
  }
  return out;
}

void write_pdf_file(const DisplayList& list, const std::string& path) {
  const double scale = list.points_per_unit;
  SurfacePtr surface(
      cairo_pdf_surface_create(path.c_str(), list.width * scale, list.height * scale));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path + ": " +
                             cairo_status_to_string(cairo_surface_status(surface.get())));
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "vsss figure");
  {
    const ContextPtr cr(cairo_create(surface.get()));
    paint(cr.get(), list, scale, false);
    cairo_show_page(cr.get());
  }
  cairo_surface_finish(surface.get());
  const cairo_status_t s = cairo_surface_status(surface.get());
  if (s != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot write " + path + ": " + cairo_status_to_string(s));
}

}  // namespace vsss::reports
