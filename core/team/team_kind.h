// Who plays a team in a match: the strategy core, or one of the simulator's baseline opponents.
// This is the one registry of the kinds and their names ("vsss", "chaser", ...), which the
// command line takes and match logs store. A log made by another program may name a kind this
// registry does not know: it is kept as it was written and runs no strategy.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace vsss {

class TeamKind {
 public:
  enum class Id {
    Strategy,  // the strategy core
    Idle,      // the simulator's baselines
    Chaser,
    Wall,
    Univector,
    External,  // a team this program does not control: the opponent in live play
    Unknown,   // a kind a log names that this registry does not know
  };

  struct Entry {
    Id id;
    const char* name;
    const char* description;
    bool simulated;  // the simulator can play it (vsss simulate --yellow/--blue)
  };
  // Every kind a match can be played with, the strategy first.
  static std::span<const Entry> registry();
  // The kinds the simulator plays, "vsss | idle | chaser | wall | univector": for help texts
  // and errors.
  static std::string names();

  // A kind the registry knows; nullopt otherwise.
  static std::optional<TeamKind> parse(std::string_view name);
  // A kind as a match log records it: one the registry does not know stays Unknown with its name.
  static TeamKind from_record(std::string_view name);
  // The registered kind `id` (Unknown gives an empty name).
  static TeamKind of(Id id);
  static TeamKind strategy() { return of(Id::Strategy); }

  TeamKind() : TeamKind(strategy()) {}
  Id id() const { return id_; }
  const std::string& name() const { return name_; }
  // The strategy core plays this team: its decisions can be re-executed from a log.
  bool runs_strategy() const { return id_ == Id::Strategy; }

  bool operator==(const TeamKind&) const = default;

 private:
  TeamKind(Id id, std::string name) : id_(id), name_(std::move(name)) {}
  Id id_;
  std::string name_;
};

}  // namespace vsss
