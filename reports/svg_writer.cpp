#include "reports/svg_writer.h"

#include <fmt/core.h>

#include <fstream>
#include <stdexcept>

#include "reports/html_index.h"
#include "reports/palette.h"

namespace vsss::reports {

namespace {

// Three decimals of a unit: a thousandth of a pixel or point, finer than any printer, and
// enough for a hairline's width.
std::string num(double v) {
  std::string s = fmt::format("{:.3f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// The page size: four decimals, so that 8.5 cm is 240.9449 pt.
std::string num4(double v) {
  std::string s = fmt::format("{:.4f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// XML needs the same four characters escaped as HTML.
std::string escape(const std::string& s) {
  return html_escape(s);
}

std::string paint_attributes(const std::optional<Rgb>& fill, double alpha,
                             const std::optional<Stroke>& stroke) {
  std::string a = fmt::format(" fill=\"{}\"", fill ? hex(*fill) : "none");
  if (fill && alpha < 1.0) a += fmt::format(" fill-opacity=\"{}\"", num(alpha));
  if (stroke) {
    a += fmt::format(" stroke=\"{}\" stroke-width=\"{}\"", hex(stroke->colour), num(stroke->width));
    if (stroke->dash > 0.0)
      a += fmt::format(" stroke-dasharray=\"{} {}\"", num(stroke->dash), num(stroke->dash * 0.6));
    else
      a += " stroke-linecap=\"round\"";
    a += " stroke-linejoin=\"round\"";
  }
  return a;
}

struct SvgPainter {
  std::string& out;
  int& clips;

  void operator()(const PathOp& p) const {
    if (p.points.size() < 2 || (p.fill && !p.stroke && p.points.size() < 3)) return;
    std::string d = fmt::format("M{} {}", num(p.points[0].x), num(p.points[0].y));
    for (std::size_t i = 1; i < p.points.size(); ++i)
      d += fmt::format("L{} {}", num(p.points[i].x), num(p.points[i].y));
    if (p.closed || p.fill) d += "Z";
    out += fmt::format("<path d=\"{}\"{}/>\n", d, paint_attributes(p.fill, p.fill_alpha, p.stroke));
  }
  void operator()(const CircleOp& c) const {
    out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{}/>\n", num(c.centre.x),
                       num(c.centre.y), num(c.radius), paint_attributes(c.fill, 1.0, c.stroke));
  }
  void operator()(const TextOp& t) const {
    const char* anchor = t.align == HAlign::Left     ? "start"
                         : t.align == HAlign::Centre ? "middle"
                                                     : "end";
    std::string transform;
    if (t.vertical)
      transform = fmt::format(" transform=\"rotate(-90 {} {})\"", num(t.anchor.x), num(t.anchor.y));
    out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\"{}{} fill=\"{}\"{}>{}</text>\n",
                       num(t.anchor.x), num(t.anchor.y), num(t.font_size),
                       t.bold ? " font-weight=\"bold\"" : "",
                       t.align == HAlign::Left ? "" : fmt::format(" text-anchor=\"{}\"", anchor),
                       hex(t.colour), transform, escape(t.text));
  }
  void operator()(const ClipBegin& c) const {
    ++clips;
    out += fmt::format(
        "<clipPath id=\"clip{0}\"><rect x=\"{1}\" y=\"{2}\" width=\"{3}\" height=\"{4}\"/>"
        "</clipPath>\n<g clip-path=\"url(#clip{0})\">\n",
        clips, num(c.top_left.x), num(c.top_left.y), num(c.bottom_right.x - c.top_left.x),
        num(c.bottom_right.y - c.top_left.y));
  }
  void operator()(const ClipEnd&) const { out += "</g>\n"; }
  void operator()(const GroupBegin& g) const {
    out += fmt::format("<g id=\"{}\">\n", escape(g.id));
  }
  void operator()(const GroupEnd&) const { out += "</g>\n"; }
};

}  // namespace

std::string to_svg(const DisplayList& list) {
  // A screen figure's size in px; a printed one's in pt. User units are the canvas's.
  const bool px = list.points_per_unit == kPointsPerPixel;
  const double scale = px ? 1.0 : list.points_per_unit;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{}{}\" "
      "height=\"{}{}\" viewBox=\"0 0 {} {}\" font-family=\"{}\">\n"
      "<rect width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
      num4(list.width * scale), px ? "px" : "pt", num4(list.height * scale), px ? "px" : "pt",
      num(list.width), num(list.height), escape(list.font_family), num(list.width),
      num(list.height), hex(list.background));
  int clips = 0;
  const SvgPainter painter{out, clips};
  for (const DrawOp& op : list.ops) std::visit(painter, op);
  out += "</svg>\n";
  return out;
}

void write_svg_file(const DisplayList& list, const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << to_svg(list);
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace vsss::reports
