// The page's files (view/web/), built into the binary by view/CMakeLists.txt: the viewer works
// from any directory, offline, and never reads a file at run time.
#pragma once
#include <string_view>
#include <vector>

namespace vsss::view {

struct PageAsset {
  std::string_view name;  // "index.html", "viewer.js", ...
  std::string_view content_type;
  std::string_view body;
};

// The asset of that exact name; null for any other (a name is never a path).
const PageAsset* page_asset(std::string_view name);
const std::vector<PageAsset>& page_assets();

}  // namespace vsss::view
