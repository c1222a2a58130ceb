#!/usr/bin/env bash
# Builds two tiny projects with cmake/header_check.cmake: a library that links pugixml PRIVATE
# and whose header includes it must fail with the check's message; the same library with the
# include moved into its .cpp must build.
set -euo pipefail
cmake_bin="$1"
check="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

make_project() {  # $1: dir, $2: the header's include line
  mkdir -p "$1"
  cat > "$1/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.25)
project(header_check_probe CXX)
find_package(pugixml REQUIRED)
include(${check})
add_library(probe STATIC probe.cpp)
target_include_directories(probe PUBLIC \${CMAKE_SOURCE_DIR})
target_link_libraries(probe PRIVATE pugixml::pugixml)
vsss_check_module_headers(probe)
CM
  printf '#pragma once\n%s\nint probe_value();\n' "$2" > "$1/probe.h"
  printf '#include "probe.h"\n#include <pugixml.hpp>\nint probe_value() { return pugi::xml_document().empty() ? 1 : 0; }\n' > "$1/probe.cpp"
}

make_project "$work/leak" '#include <pugixml.hpp>'
"$cmake_bin" -S "$work/leak" -B "$work/leak/build" >/dev/null
if "$cmake_bin" --build "$work/leak/build" >"$work/leak.log" 2>&1; then
  echo "FAIL: a header including a PRIVATE dependency built"; exit 1
fi
grep -q "pugixml::pugixml is a PRIVATE dependency of probe" "$work/leak.log" ||
  { echo "FAIL: the build failed without the check's message:"; cat "$work/leak.log"; exit 1; }

make_project "$work/clean" ''
"$cmake_bin" -S "$work/clean" -B "$work/clean/build" >/dev/null
"$cmake_bin" --build "$work/clean/build" >"$work/clean.log" 2>&1 ||
  { echo "FAIL: the clean module did not build:"; cat "$work/clean.log"; exit 1; }
# A header with no .cpp of its own is compiled alone: one that needs what another header of the
# folder brings in (<string>, which probe.h includes, and probe.h comes first in the unit of all
# the headers) must fail, in its own unit.
make_project "$work/alone" '#include <string>'
printf '#pragma once\ninline std::string probe_name() { return "probe"; }\n' > "$work/alone/wording.h"
"$cmake_bin" -S "$work/alone" -B "$work/alone/build" >/dev/null
if "$cmake_bin" --build "$work/alone/build" >"$work/alone.log" 2>&1; then
  echo "FAIL: a header that does not compile on its own built"; exit 1
fi
grep -q "wording_h.cpp" "$work/alone.log" ||
  { echo "FAIL: the build failed elsewhere:"; cat "$work/alone.log"; exit 1; }
echo "ok: the leak fails the build, a header that needs another fails it, the clean module builds"
