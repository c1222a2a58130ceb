// cairo behind a small interface: a display list rendered to pixels (which png_encoder.h
// writes) or to a PDF file, and the text metrics every output shares. cairo's header stays in
// cairo_renderer.cpp. Text is set with cairo's toy font API, which finds the family through
// fontconfig; the PDF surface embeds the subset of the font used.
#pragma once
#include <memory>
#include <string>

#include "reports/display_list.h"
#include "reports/raster_image.h"

namespace vsss::reports {

struct TextMetrics {
  double advance = 0.0;  // the width the text takes along its baseline
  double ascent = 0.0, descent = 0.0;
};

// Measures text in one font family; the measures are those of the renderers below.
class TextMeasurer {
 public:
  explicit TextMeasurer(const std::string& family);
  ~TextMeasurer();
  TextMeasurer(const TextMeasurer&) = delete;
  TextMeasurer& operator=(const TextMeasurer&) = delete;

  TextMetrics measure(const std::string& text, double font_size, bool bold) const;
  // The height of a capital H over the em size.
  double cap_ratio() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Why text cannot be set in `family`: it is neither a family installed here nor one of
// fontconfig's generic names (sans-serif, serif, monospace, ...), so fontconfig would set it in
// another family without a word; the message names the family it would use. Empty when it can.
std::string unavailable_font_family(const std::string& family);

RasterImage rasterise(const DisplayList& list, double pixels_per_unit);
// One page of the canvas's size (list.points_per_unit points a unit).
// Throws std::runtime_error naming the path when the file cannot be written.
void write_pdf_file(const DisplayList& list, const std::string& path);

}  // namespace vsss::reports
