// A canvas rendered to pixels: 8-bit RGB, row after row, top row first.
#pragma once
#include <cstdint>
#include <vector>

#include "reports/display_list.h"

namespace vsss::reports {

struct RasterImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

  Rgb at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return {};
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                           static_cast<std::size_t>(x)) *
                          3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

}  // namespace vsss::reports
