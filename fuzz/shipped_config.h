// The shipped configuration (config/ of the source tree the target was built from), for targets
// that need a real file beside their input: the leaf defaults of strategy.json for a tree. Read
// once per process; a missing file stops the target, as no input could be judged without it.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace vsss::fuzz {

inline std::string shipped_config_text(const std::string& name) {
  const std::string path = std::string(VSSS_FUZZ_CONFIG_DIR) + "/" + name;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: cannot open (the fuzz target needs the shipped config)\n",
                 path.c_str());
    std::abort();
  }
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace vsss::fuzz
