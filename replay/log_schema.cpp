#include "replay/log_schema.h"

#include <cmath>

namespace vsss::replay::detail {

// Keep in step with docs/log-format.md. Team is always the integer code of TeamColor (0 blue,
// 1 yellow, 2 none); the tables with one row per team tick use id = frame * 2 + team as key.
// Format 2: the frames' and ticks' blobs are in `chunks` (replay/log_chunk.h), not in their rows.
const char* const kSchemaSql = R"sql(
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE team_colors (team INTEGER PRIMARY KEY, color TEXT NOT NULL);
INSERT INTO team_colors VALUES (0, 'blue'), (1, 'yellow'), (2, 'none');
CREATE TABLE roles (role INTEGER PRIMARY KEY, name TEXT NOT NULL);
INSERT INTO roles VALUES (0, 'goalkeeper'), (1, 'main'), (2, 'assistant');
CREATE TABLE teams (team INTEGER PRIMARY KEY, name TEXT NOT NULL, kind TEXT NOT NULL,
                    defends_positive_x INTEGER NOT NULL, swaps_sides_at_half INTEGER NOT NULL);
CREATE TABLE config_files (team INTEGER NOT NULL, name TEXT NOT NULL, text TEXT NOT NULL,
                           PRIMARY KEY (team, name));
CREATE TABLE strings (id INTEGER PRIMARY KEY, text TEXT NOT NULL);
CREATE TABLE frames (
  frame INTEGER PRIMARY KEY, time_s REAL,
  ball_seen INTEGER, ball_x REAL, ball_y REAL,
  ball_has_velocity INTEGER, ball_vx REAL, ball_vy REAL);
CREATE TABLE ticks (
  id INTEGER PRIMARY KEY, frame INTEGER NOT NULL, team INTEGER NOT NULL, time_s REAL,
  world_ns INTEGER, coach_ns INTEGER, total_ns INTEGER,
  robot0 INTEGER, role0 INTEGER, robot1 INTEGER, role1 INTEGER, robot2 INTEGER, role2 INTEGER);
CREATE TABLE chunks (
  chunk INTEGER PRIMARY KEY, first_frame INTEGER NOT NULL, last_frame INTEGER NOT NULL,
  items INTEGER NOT NULL, codec INTEGER NOT NULL, raw_bytes INTEGER NOT NULL,
  xxh64 INTEGER NOT NULL, data BLOB NOT NULL);
CREATE TABLE role_switches (
  id INTEGER PRIMARY KEY, team INTEGER NOT NULL, frame INTEGER NOT NULL, time_s REAL,
  robot INTEGER NOT NULL, from_role TEXT NOT NULL, to_role TEXT NOT NULL, reason TEXT NOT NULL,
  costs TEXT NOT NULL);
CREATE INDEX role_switches_by_frame ON role_switches (frame);
CREATE TABLE referee (
  id INTEGER PRIMARY KEY, frame INTEGER NOT NULL, foul TEXT NOT NULL, team INTEGER NOT NULL,
  quadrant INTEGER NOT NULL, timestamp_s REAL, half TEXT NOT NULL);
CREATE TABLE events (
  id INTEGER PRIMARY KEY, frame INTEGER NOT NULL, time_s REAL, kind TEXT NOT NULL,
  team INTEGER NOT NULL, robot INTEGER NOT NULL, detail TEXT NOT NULL, reason TEXT NOT NULL);
CREATE TABLE latency (
  id INTEGER PRIMARY KEY, frame INTEGER NOT NULL, team INTEGER NOT NULL,
  arrival_to_command_ns INTEGER NOT NULL, frames_skipped INTEGER NOT NULL);
)sql";

bool column_exact(double v) {
  return !std::isnan(v) && !(v == 0.0 && std::signbit(v));
}

std::optional<TeamColor> team_from_code(std::int64_t code) {
  if (code < 0 || code > 2) return std::nullopt;
  return static_cast<TeamColor>(code);
}

std::optional<Role> role_from_code(std::int64_t code) {
  if (code < 0 || code >= kRoleCount) return std::nullopt;
  return static_cast<Role>(code);
}

std::optional<Role> role_from_name(std::string_view name) {
  for (int i = 0; i < kRoleCount; ++i)
    if (name == to_string(static_cast<Role>(i))) return static_cast<Role>(i);
  return std::nullopt;
}

std::optional<Half> half_from_name(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(Half::PenaltyShootouts); ++i)
    if (name == to_string(static_cast<Half>(i))) return static_cast<Half>(i);
  return std::nullopt;
}

}  // namespace vsss::replay::detail
