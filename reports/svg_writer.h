// A display list as SVG, written by this module rather than by cairo: cairo's SVG surface
// (1.16) turns every glyph into a <symbol> drawn with <use>, so a figure's labels could not be
// edited, searched or restyled. Here text stays <text> in the canvas's font family, shapes are
// <path> and <circle>, clips <clipPath>, and named groups (Canvas::begin_group) <g id="...">.
#pragma once
#include <string>

#include "reports/display_list.h"

namespace vsss::reports {

std::string to_svg(const DisplayList& list);
// Throws std::runtime_error naming the path when the file cannot be written.
void write_svg_file(const DisplayList& list, const std::string& path);

}  // namespace vsss::reports
