// Helpers for the analysis tests: a match log staged frame by frame with MatchLogWriter, so that
// each test knows every value the analysis reads and can compute the expected tables by hand.
// Frames are 1/60 s apart; the yellow team runs the shipped configuration (config/), so its
// traces refer to the real trees; blue is a "chaser" without traces unless a test adds them.
#pragma once
#include <gtest/gtest.h>
#include "tests/support/temp_dir.h"

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "core/team/team_config.h"
#include "replay/match_log_reader.h"
#include "replay/match_log_writer.h"

namespace vsss::analysis::test {

using vsss::test::TempDir;

inline constexpr double kPeriodS = 1.0 / 60.0;

// Yellow: vsss with the shipped configuration; blue: a chaser. Blue defends x < 0.
inline replay::MatchMetadata staged_metadata() {
  replay::MatchMetadata meta;
  meta.match_seed = 7;
  meta.source = "simulate";
  meta.field = FieldGeometry::division_b();
  replay::TeamInfo yellow;
  yellow.color = TeamColor::Yellow;
  yellow.name = "staged yellow";
  yellow.kind = TeamKind::strategy();
  yellow.defends_positive_x = true;  // blue on the left
  yellow.config_files = load_team_config("config", meta.field).files;
  replay::TeamInfo blue;
  blue.color = TeamColor::Blue;
  blue.name = "staged blue";
  blue.kind = TeamKind::of(TeamKind::Id::Chaser);
  meta.teams = {yellow, blue};
  return meta;
}

// Frame n at n/60 s: the ball unseen, three robots of each team seen far from everything
// (yellow on y = +0.5, blue on y = -0.5), at rest.
inline Frame staged_frame(std::int64_t n) {
  Frame f;
  f.number = n;
  f.time_s = static_cast<double>(n) * kPeriodS;
  for (int id = 0; id < 3; ++id) {
    RobotObservation y, b;
    y.id = b.id = id;
    y.seen = b.seen = true;
    y.pose.position_m = {-0.5 + 0.5 * id, 0.5};
    b.pose.position_m = {-0.5 + 0.5 * id, -0.5};
    f.yellow.push_back(y);
    f.blue.push_back(b);
  }
  return f;
}

// A tick of frame n: robots 0, 1, 2 as main, assistant, goalkeeper, nothing ticked.
inline TickTrace staged_trace(std::int64_t n) {
  TickTrace t;
  t.frame_number = n;
  t.time_s = static_cast<double>(n) * kPeriodS;
  const Role roles[3] = {Role::Main, Role::Assistant, Role::Goalkeeper};
  for (int id = 0; id < 3; ++id) {
    RobotTrace r;
    r.robot_id = id;
    r.role = roles[id];
    t.robots.push_back(r);
  }
  return t;
}

// Writes the log, then reads and analyses it.
struct StagedMatch {
  TempDir dir;
  std::string path = dir.file("staged.vsslog");
  replay::MatchMetadata meta = staged_metadata();

  MatchAnalysis analyse_with(const std::function<void(replay::MatchLogWriter&)>& stage,
                             const AnalysisOptions& options = {}) {
    {
      replay::MatchLogWriter w(path, meta);
      stage(w);
      w.close();
    }
    const auto log = replay::MatchLogReader::open(path);
    return analyse(log, options);
  }
};

// The tree of `role` in the shipped configuration, and the id of its first node of `type`.
inline const bt::TreeDefinition& shipped_tree(Role role) {
  static const TeamConfig config = load_team_config("config");
  return *config.trees[static_cast<int>(role)];
}
inline std::uint16_t node_of_type(Role role, const std::string& type) {
  for (const auto& n : shipped_tree(role).nodes)
    if (n.type == type) return n.id;
  ADD_FAILURE() << "no node of type " << type;
  return 0;
}

// The row of `table` whose cells under the given columns have the given texts.
inline std::optional<std::size_t> find_row(
    const Table& table, const std::vector<std::pair<std::string, std::string>>& match) {
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    bool all = true;
    for (const auto& [column, text] : match)
      if (cell_text(table.at(r, column)) != text) all = false;
    if (all) return r;
  }
  return std::nullopt;
}

// By value: the tables are usually a temporary.
inline Table table_named(const std::vector<Table>& tables, const std::string& name) {
  for (const Table& t : tables)
    if (t.name == name) return t;
  throw std::out_of_range("no table " + name);
}

}  // namespace vsss::analysis::test
