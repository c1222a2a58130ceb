// The match log (docs/architecture.md, contract 4): one SQLite 3 file per match, suffix .vsslog,
// holding the metadata and configuration needed to re-execute, every input frame and referee
// command, every team tick's trace, the match events and, for live play, latency figures.
// docs/log-format.md describes the file for anyone querying it with sqlite3 or Python.
// This header holds the value types shared by MatchLogWriter and MatchLogReader.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/geometry/field_geometry.h"
#include "core/referee/team_sides.h"
#include "core/team/team_kind.h"
#include "core/world/frame.h"

namespace vsss::replay {

// The version of the file layout. A reader reads every minor version of its major (a minor
// version only adds tables, columns or meta keys) and refuses a newer major.
// 1.1: teams.defends_positive_x, events.reason; 1.2: teams.swaps_sides_at_half. 2.0: the blobs
// of about a second of match compressed and checksummed together in `chunks`.
inline constexpr int kLogFormatMajor = 2;
inline constexpr int kLogFormatMinor = 0;
inline constexpr const char* kLogSuffix = ".vsslog";

struct TeamInfo {
  TeamColor color = TeamColor::None;
  std::string name;
  TeamKind kind;
  // The side it defended at the first half's kick-off: the goal at +x (true) or at -x. Logs of
  // format 1.0 held it as the text meta "extra.blue_on_left"; the reader turns that into this.
  bool defends_positive_x = false;
  // Everything the team ran with, file name -> file text: behaviour trees, positioning samples,
  // parameters. Enough to rebuild the team for re-execution without the original files.
  std::map<std::string, std::string> config_files;
  // Whether it changed ends at half time (core/referee/team_sides.h). Logs before format 1.2
  // have no such column: their matches were played on one side throughout, and read so.
  bool swaps_sides_at_half = false;

  // The strategy core played this team and the log holds what it ran with: its decisions can be
  // re-executed.
  bool runs_strategy() const { return kind.runs_strategy() && !config_files.empty(); }
  TeamSides sides() const { return {defends_positive_x, swaps_sides_at_half}; }
  // The side it defended in `half` (the half of the referee command in force).
  bool defends_positive_x_in(Half half) const { return sides().defends_positive_x(half); }
  bool operator==(const TeamInfo&) const = default;
};

struct MatchMetadata {
  int format_major = 0;  // set by the writer; the reader reports the file's
  int format_minor = 0;
  std::string software_version;  // the writer fills these three when left empty
  std::string software_commit;
  std::string created_utc;  // ISO 8601, "2024-05-01T12:34:56Z"
  std::uint64_t match_seed = 0;
  std::string source;  // "simulate" | "live"
  FieldGeometry field;
  std::vector<TeamInfo> teams;  // at most one per colour
  std::map<std::string, std::string> extra;
};

// Goals, fouls, half changes and the like.
struct MatchEvent {
  std::int64_t frame = 0;
  double time_s = 0.0;
  std::string kind;  // "goal", "foul", "half", ...
  TeamColor team = TeamColor::None;
  int robot_id = -1;   // -1 when no robot is concerned
  std::string detail;  // a foul's name ("PENALTY_KICK"), a goal's score ("1-0"), ...
  std::string reason;  // why: the rule a foul was called by; empty when there is none

  bool operator==(const MatchEvent&) const = default;
};

// Live play only: how late the commands of one team tick were.
struct LatencySample {
  TeamColor team = TeamColor::None;
  std::int64_t frame = 0;
  std::int64_t arrival_to_command_ns = 0;  // frame arrival to the command leaving for the radio
  int frames_skipped = 0;  // frames dropped before this one because the tick was late

  bool operator==(const LatencySample&) const = default;
};

}  // namespace vsss::replay
