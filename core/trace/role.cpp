#include "core/trace/role.h"

namespace vsss {

const char* to_string(Role r) {
  switch (r) {
    case Role::Goalkeeper: return "goalkeeper";
    case Role::Main: return "main";
    case Role::Assistant: return "assistant";
  }
  return "?";
}

std::optional<Role> role_from_string(std::string_view s) {
  for (Role r : {Role::Goalkeeper, Role::Main, Role::Assistant})
    if (s == to_string(r)) return r;
  return std::nullopt;
}

}  // namespace vsss
