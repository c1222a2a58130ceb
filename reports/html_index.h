// The report's index.html: the match summary, then every figure (inline <img>) and every table
// (a link to its CSV file and its first rows inline), each with its one-line caption. A single
// self-contained file with relative links, no script and no external style, so that it opens
// from the file system in any browser.
#pragma once
#include <string>
#include <vector>

#include "analysis/table.h"
#include "reports/report_file.h"

namespace vsss::reports {

struct IndexContent {
  std::string title;                // "vsss match report: ..."
  analysis::Table summary;          // shown whole at the top
  std::string summary_file;         // its CSV file
  std::vector<ReportFile> figures;  // in order, grouped under their sections
  // Each table and the name of its CSV file.
  std::vector<std::pair<const analysis::Table*, std::string>> tables;
  std::size_t max_inline_rows = 12;  // longer tables are cut, the CSV holds all
  // Every X.png figure has the same drawing as X.svg beside it (the match report's do): linked.
  bool svg_beside_png = false;
};

std::string index_html(const IndexContent& content);
// "<" ">" "&" "\"" escaped.
std::string html_escape(const std::string& text);

}  // namespace vsss::reports
