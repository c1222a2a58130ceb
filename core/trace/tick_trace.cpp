#include "core/trace/tick_trace.h"

namespace vsss {

const char* to_string(Role r) {
  switch (r) {
    case Role::Goalkeeper: return "goalkeeper";
    case Role::Main: return "main";
    case Role::Assistant: return "assistant";
  }
  return "?";
}

}  // namespace vsss
