// What a fuzz target asserts beyond "no crash, no sanitizer report": a property of the parser's
// answer (an accepted packet is sane, a decoded blob re-encodes to the same bytes). A broken one
// aborts with the property's text, which libFuzzer reports as a crash with the input saved.
#pragma once
#include <cstdio>
#include <cstdlib>

namespace vsss::fuzz {

inline void require(bool holds, const char* property) {
  if (holds) return;
  std::fprintf(stderr, "fuzz property broken: %s\n", property);
  std::abort();
}

}  // namespace vsss::fuzz
