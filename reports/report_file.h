// One file of a report as index.html lists it.
#pragma once
#include <filesystem>
#include <string>

namespace vsss::reports {

struct ReportFile {
  std::string name;     // relative to the report's directory
  std::string caption;  // one line saying what it shows
  std::string section;  // the heading it is listed under in index.html
};

// The name of the SVG the report writes beside a figure's PNG: X.svg beside X.png.
inline std::string svg_beside(const std::string& png) {
  return std::filesystem::path(png).replace_extension(".svg").string();
}

}  // namespace vsss::reports
