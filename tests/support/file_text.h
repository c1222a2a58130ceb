// Whole-file reads and writes for the tests that check what a command left on disk.
#pragma once
#include <fstream>
#include <sstream>
#include <string>

namespace vsss::test {

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace vsss::test
