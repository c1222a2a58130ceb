#include "core/team/team_kind.h"

namespace vsss {

namespace {
constexpr TeamKind::Entry kRegistry[] = {
    {TeamKind::Id::Strategy, "vsss", "the strategy core (this program's team)", true},
    {TeamKind::Id::Idle, "idle", "robots that never move", true},
    {TeamKind::Id::Chaser, "chaser", "every robot drives at the ball", true},
    {TeamKind::Id::Wall, "wall", "a keeper on its line and two robots guarding the goal", true},
    {TeamKind::Id::Univector, "univector",
     "univector-field navigation: a keeper, a defender and an attacker, as most VSSS teams play",
     true},
    {TeamKind::Id::External, "opponent", "another program's team, in live play", false},
};
}  // namespace

std::span<const TeamKind::Entry> TeamKind::registry() {
  return kRegistry;
}

std::string TeamKind::names() {
  std::string out;
  for (const Entry& e : kRegistry)
    if (e.simulated) out += (out.empty() ? "" : " | ") + std::string(e.name);
  return out;
}

std::optional<TeamKind> TeamKind::parse(std::string_view name) {
  for (const Entry& e : kRegistry)
    if (name == e.name) return TeamKind(e.id, e.name);
  return std::nullopt;
}

TeamKind TeamKind::of(Id id) {
  for (const Entry& e : kRegistry)
    if (e.id == id) return TeamKind(e.id, e.name);
  return TeamKind(Id::Unknown, "");
}

TeamKind TeamKind::from_record(std::string_view name) {
  if (auto k = parse(name)) return *k;
  return TeamKind(Id::Unknown, std::string(name));
}

}  // namespace vsss
