// The three roles the Coach gives (the source design: goalkeeper, main, assistant), with their
// names as configuration files, match logs and reports write them.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace vsss {

enum class Role : std::uint8_t { Goalkeeper = 0, Main = 1, Assistant = 2 };
inline constexpr int kRoleCount = 3;

// "goalkeeper", "main", "assistant".
const char* to_string(Role r);
// The inverse of to_string; nullopt for any other text.
std::optional<Role> role_from_string(std::string_view s);

}  // namespace vsss
