// Helpers shared by the match log tests: a fresh temporary directory, a synthetic match written
// to a file, and bit-exact comparisons of frames and traces.
#pragma once
#include <gtest/gtest.h>
#include <sqlite3.h>
#include "tests/support/temp_dir.h"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "replay/match_log_reader.h"
#include "replay/match_log_synthetic.h"
#include "replay/match_log_writer.h"

namespace vsss::replay::test {

using vsss::test::TempDir;

inline std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

#define VSSS_EXPECT_SAME_DOUBLE(a, b) \
  EXPECT_EQ(bits(a), bits(b)) << #a << " = " << (a) << " vs " << (b)

inline void expect_same_vec(Vec2 a, Vec2 b) {
  VSSS_EXPECT_SAME_DOUBLE(a.x, b.x);
  VSSS_EXPECT_SAME_DOUBLE(a.y, b.y);
}

inline void expect_same_robot(const RobotObservation& a, const RobotObservation& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.seen, b.seen);
  expect_same_vec(a.pose.position_m, b.pose.position_m);
  VSSS_EXPECT_SAME_DOUBLE(a.pose.heading_rad, b.pose.heading_rad);
  EXPECT_EQ(a.has_velocity, b.has_velocity);
  expect_same_vec(a.velocity_mps, b.velocity_mps);
  VSSS_EXPECT_SAME_DOUBLE(a.angular_velocity_radps, b.angular_velocity_radps);
}

// Bit-exact, so NaN and -0.0 count (operator== cannot see either).
inline void expect_same_frame(const Frame& a, const Frame& b) {
  SCOPED_TRACE("frame " + std::to_string(a.number));
  EXPECT_EQ(a.number, b.number);
  VSSS_EXPECT_SAME_DOUBLE(a.time_s, b.time_s);
  EXPECT_EQ(a.ball.seen, b.ball.seen);
  expect_same_vec(a.ball.position_m, b.ball.position_m);
  EXPECT_EQ(a.ball.has_velocity, b.ball.has_velocity);
  expect_same_vec(a.ball.velocity_mps, b.ball.velocity_mps);
  ASSERT_EQ(a.yellow.size(), b.yellow.size());
  for (std::size_t i = 0; i < a.yellow.size(); ++i) expect_same_robot(a.yellow[i], b.yellow[i]);
  ASSERT_EQ(a.blue.size(), b.blue.size());
  for (std::size_t i = 0; i < a.blue.size(); ++i) expect_same_robot(a.blue[i], b.blue[i]);
}

// Field by field, doubles bit-exact; the RRT trees are not stored, so `b` must have none.
// `purpose_may_be_lost`: the log's strings table is damaged, so a purpose may read "?".
inline void expect_same_trace(const TickTrace& a, const TickTrace& b,
                              bool purpose_may_be_lost = false) {
  SCOPED_TRACE("trace of frame " + std::to_string(a.frame_number));
  EXPECT_EQ(a.frame_number, b.frame_number);
  VSSS_EXPECT_SAME_DOUBLE(a.time_s, b.time_s);
  EXPECT_EQ(a.world_ns, b.world_ns);
  EXPECT_EQ(a.coach_ns, b.coach_ns);
  EXPECT_EQ(a.total_ns, b.total_ns);
  ASSERT_EQ(a.switches.size(), b.switches.size());
  for (std::size_t i = 0; i < a.switches.size(); ++i) {
    const auto &x = a.switches[i], &y = b.switches[i];
    EXPECT_EQ(x.robot_id, y.robot_id);
    EXPECT_EQ(x.from, y.from);
    EXPECT_EQ(x.to, y.to);
    EXPECT_EQ(x.reason, y.reason);
    ASSERT_EQ(x.costs.size(), y.costs.size());
    for (std::size_t k = 0; k < x.costs.size(); ++k) {
      EXPECT_EQ(x.costs[k].robot_id, y.costs[k].robot_id);
      VSSS_EXPECT_SAME_DOUBLE(x.costs[k].to_ball_s, y.costs[k].to_ball_s);
      VSSS_EXPECT_SAME_DOUBLE(x.costs[k].to_own_goal_m, y.costs[k].to_own_goal_m);
    }
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const RobotTrace &x = a.robots[i], &y = b.robots[i];
    SCOPED_TRACE("robot slot " + std::to_string(i));
    EXPECT_EQ(x.robot_id, y.robot_id);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.present, y.present);
    EXPECT_EQ(x.root_status, y.root_status);
    EXPECT_EQ(x.nodes, y.nodes);
    EXPECT_EQ(x.halted, y.halted);
    expect_same_vec(x.target_m, y.target_m);
    VSSS_EXPECT_SAME_DOUBLE(x.command.left_radps, y.command.left_radps);
    VSSS_EXPECT_SAME_DOUBLE(x.command.right_radps, y.command.right_radps);
    EXPECT_EQ(x.tree_ns, y.tree_ns);
    EXPECT_EQ(x.control_ns, y.control_ns);
    ASSERT_EQ(x.rrt_calls.size(), y.rrt_calls.size());
    for (std::size_t k = 0; k < x.rrt_calls.size(); ++k) {
      const RrtCall &c = x.rrt_calls[k], &d = y.rrt_calls[k];
      if (!(purpose_may_be_lost && d.purpose == "?")) {
        EXPECT_EQ(c.purpose, d.purpose);
      }
      expect_same_vec(c.start_m, d.start_m);
      expect_same_vec(c.goal_m, d.goal_m);
      expect_same_vec(c.start_used_m, d.start_used_m);
      expect_same_vec(c.goal_used_m, d.goal_used_m);
      EXPECT_EQ(c.seed, d.seed);
      EXPECT_EQ(c.max_iterations, d.max_iterations);
      EXPECT_EQ(c.iterations, d.iterations);
      EXPECT_EQ(c.solved, d.solved);
      ASSERT_EQ(c.path_m.size(), d.path_m.size());
      for (std::size_t p = 0; p < c.path_m.size(); ++p) expect_same_vec(c.path_m[p], d.path_m[p]);
      EXPECT_EQ(c.tree_vertices, d.tree_vertices);
      EXPECT_EQ(c.tree_edges, d.tree_edges);
      EXPECT_EQ(c.duration_ns, d.duration_ns);
      EXPECT_TRUE(d.tree_vertex_m.empty());
      EXPECT_TRUE(d.tree_edge.empty());
    }
  }
}

// What a synthetic match of `frames` frames wrote, to compare with what is read back.
struct WrittenMatch {
  MatchMetadata meta;
  std::vector<Frame> frames;
  std::vector<TickTrace> traces[2];  // by TeamColor code
};

inline WrittenMatch write_synthetic_match(const std::string& path, int frames,
                                          SyntheticMatchOptions options = {}) {
  SyntheticMatch match(options);
  WrittenMatch w;
  w.meta = match.metadata();
  MatchLogWriter writer(path, w.meta);
  for (int i = 0; i < frames; ++i) {
    Frame f = match.next_frame();
    writer.add_frame(f);
    w.frames.push_back(std::move(f));
    for (auto team : {TeamColor::Blue, TeamColor::Yellow}) {
      TickTrace t = match.trace(team);
      w.traces[static_cast<int>(team)].push_back(t);
      writer.add_trace(team, std::move(t));
    }
  }
  writer.close();
  return w;
}

inline std::uintmax_t file_size(const std::string& path) {
  return std::filesystem::file_size(path);
}

// Runs SQL statements on a log, as a user with sqlite3 (or a forger) would.
inline void sql(const std::string& path, const std::string& statement) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, statement.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "") << ": " << statement;
  sqlite3_free(error);
  sqlite3_close(db);
}

// The rows a query gives, each as its columns' text joined by ",", opened read-only (as a reader
// of a live log is).
inline std::vector<std::string> sql_rows(const std::string& path, const std::string& query) {
  std::vector<std::string> rows;
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  char* error = nullptr;
  const auto add = [](void* out, int n, char** values, char**) {
    std::string row;
    for (int i = 0; i < n; ++i) row += (i ? "," : "") + std::string(values[i] ? values[i] : "");
    static_cast<std::vector<std::string>*>(out)->push_back(row);
    return 0;
  };
  EXPECT_EQ(sqlite3_exec(db, query.c_str(), add, &rows, &error), SQLITE_OK)
      << (error ? error : "") << ": " << query;
  sqlite3_free(error);
  sqlite3_close(db);
  return rows;
}

}  // namespace vsss::replay::test
