#include "reports/html_index.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace vsss::reports {

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1250px; color: #222; }
h1 { font-size: 1.5em; } h2 { margin-top: 1.8em; border-bottom: 1px solid #ccc; }
figure { margin: 1.2em 0; } figcaption { color: #444; margin-top: .3em; }
img { max-width: 100%; border: 1px solid #ddd; }
table { border-collapse: collapse; font-size: .85em; margin: .4em 0; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
th { background: #f0f0f0; } td.text { text-align: left; }
.caption { color: #444; } .more { color: #777; font-size: .85em; }
nav a { margin-right: 1em; }
)";

std::string anchor_of(const std::string& section) {
  std::string out;
  for (char c : section) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

std::string table_html(const analysis::Table& t, std::size_t max_rows) {
  std::string out = "<table>\n<tr>";
  for (const std::string& c : t.columns) out += fmt::format("<th>{}</th>", html_escape(c));
  out += "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size() && r < max_rows; ++r) {
    out += "<tr>";
    for (const analysis::Cell& c : t.rows[r]) {
      const bool text = std::holds_alternative<std::string>(c);
      out += fmt::format("<td{}>{}</td>", text ? " class=\"text\"" : "",
                         html_escape(analysis::cell_text(c)));
    }
    out += "</tr>\n";
  }
  out += "</table>\n";
  if (t.rows.size() > max_rows)
    out += fmt::format("<p class=\"more\">first {} of {} rows; the CSV file holds them all</p>\n",
                       max_rows, t.rows.size());
  if (t.rows.empty()) out += "<p class=\"more\">no rows in this match</p>\n";
  return out;
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string index_html(const IndexContent& content) {
  std::vector<std::string> sections;
  for (const ReportFile& f : content.figures)
    if (std::find(sections.begin(), sections.end(), f.section) == sections.end())
      sections.push_back(f.section);
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n"
      "<style>{}</style>\n</head>\n<body>\n<h1>{}</h1>\n<nav>",
      html_escape(content.title), kStyle, html_escape(content.title));
  out += "<a href=\"#summary\">Summary</a>";
  for (const std::string& s : sections)
    out += fmt::format("<a href=\"#{}\">{}</a>", anchor_of(s), html_escape(s));
  out += "<a href=\"#tables\">Tables</a></nav>\n";
  out += fmt::format(
      "<h2 id=\"summary\">Summary</h2>\n<p class=\"caption\">{} <a href=\"{}\">{}</a></p>\n",
      html_escape(content.summary.description), html_escape(content.summary_file),
      html_escape(content.summary_file));
  out += table_html(content.summary, content.summary.rows.size());
  for (const std::string& s : sections) {
    out += fmt::format("<h2 id=\"{}\">{}</h2>\n", anchor_of(s), html_escape(s));
    for (const ReportFile& f : content.figures) {
      if (f.section != s) continue;
      const bool png = std::filesystem::path(f.name).extension() == ".png";
      const std::string svg =
          content.svg_beside_png && png
              ? fmt::format(" (<a href=\"{}\">SVG</a>)", html_escape(svg_beside(f.name)))
              : std::string();
      out += fmt::format(
          "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><figcaption>{1} "
          "<code>{0}</code>{2}</figcaption></figure>\n",
          html_escape(f.name), html_escape(f.caption), svg);
    }
  }
  out += "<h2 id=\"tables\">Tables</h2>\n";
  for (const auto& [table, file] : content.tables) {
    out += fmt::format("<h3>{}</h3>\n<p class=\"caption\">{} <a href=\"{}\">{}</a></p>\n",
                       html_escape(table->name), html_escape(table->description), html_escape(file),
                       html_escape(file));
    out += table_html(*table, content.max_inline_rows);
  }
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace vsss::reports
