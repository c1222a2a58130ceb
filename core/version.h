// The software version and the git commit it was built from, stamped at build time.
#pragma once
#include <string_view>

namespace vsss {
std::string_view software_version();
std::string_view software_commit();
}  // namespace vsss
