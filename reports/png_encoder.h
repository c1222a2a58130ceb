// A raster as a PNG file, encoded here with zlib at its fastest level rather than by cairo's
// writer (libpng at zlib's default level): the report writes dozens of figures, and the default
// level took a quarter of its time (perf, docs/figures.md) for files of flat colours that
// compress well anyway.
#pragma once
#include <string>

#include "reports/raster_image.h"

namespace vsss::reports {

// Throws std::runtime_error naming the path when the file cannot be written.
void write_png(const RasterImage& image, const std::string& path);

}  // namespace vsss::reports
