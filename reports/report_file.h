// One file of a report as index.html lists it.
#pragma once
#include <string>

namespace vsss::reports {

struct ReportFile {
  std::string name;     // relative to the report's directory
  std::string caption;  // one line saying what it shows
  std::string section;  // the heading it is listed under in index.html
};

}  // namespace vsss::reports
