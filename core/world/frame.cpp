#include "core/world/frame.h"

namespace vsss {

const char* to_string(TeamColor c) {
  switch (c) {
    case TeamColor::Blue: return "blue";
    case TeamColor::Yellow: return "yellow";
    case TeamColor::None: break;
  }
  return "none";
}

}  // namespace vsss
