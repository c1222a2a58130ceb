// Re-execution over a simulated match's log: verify passes on the log as written and names the
// frame of a tampered row; diff finds nothing with the recorded configuration and frames with a
// changed one; regenerated RRT trees have the recorded sizes, and a warm start a few seconds
// before a frame regenerates the same trees as a re-execution from the first frame.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <bit>
#include <filesystem>
#include <set>

#include "replay/replay.h"
#include "sim/match_recording.h"
#include "sim/physics_profile.h"
#include "tests/support/config_overrides.h"
#include "tests/support/temp_dir.h"

namespace vsss::replay {
namespace {

namespace fs = std::filesystem;

// Both teams play the strategy so that both sides (defends +x and -x) are re-executed.
constexpr double kDurationS = 20.0;

class ReexecutionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("vsss-replay-test");
    sim::MatchSettings s;
    s.seed = 7;
    s.duration_s = kDurationS;
    s.yellow = s.blue = TeamKind::strategy();
    // The approaches by the univector field plan no tree near the ball: off, so that both teams
    // plan RRT trees for the trees' tests.
    s.yellow_config = std::make_shared<const TeamConfig>(test::rrt_only_config(s.field));
    s.blue_config = s.yellow_config;
    // These tests need both teams to grow RRT trees well into the match. The strategy, tuned to
    // the simulator before its FIRASim calibration, does so in these 20 s with that physics; with
    // the calibrated one it plans fewer detours (one team grows none). Replay is the subject here,
    // not physics, so the match keeps the physics it was chosen with.
    s.physics = sim::physics_profile("legacy");
    s.physics_profile = "legacy";
    SteadyClock clock;
    frames_ = sim::record_match(s, sim::match_metadata(s), path(), clock).frames;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string path() { return dir_->file("match.vsslog"); }
  // A copy of the log to tamper with.
  static std::string copy(const std::string& name) {
    const auto p = dir_->path() / name;
    fs::copy_file(path(), p, fs::copy_options::overwrite_existing);
    return p.string();
  }
  static void sql(const std::string& file, const std::string& statement) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, statement.c_str(), nullptr, nullptr, &error);
    EXPECT_EQ(rc, SQLITE_OK) << (error ? error : "");
    sqlite3_free(error);
    EXPECT_EQ(sqlite3_changes(db), 1) << statement;
    sqlite3_close(db);
  }
  // Statements that change any number of rows (at least one).
  static void sql_rows(const std::string& file, const std::string& statements) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, statements.c_str(), nullptr, nullptr, &error);
    EXPECT_EQ(rc, SQLITE_OK) << (error ? error : "");
    sqlite3_free(error);
    EXPECT_GT(sqlite3_total_changes(db), 0) << statements;
    sqlite3_close(db);
  }

  static test::TempDir* dir_;
  static std::int64_t frames_;
  SteppingClock clock_;
};

test::TempDir* ReexecutionTest::dir_ = nullptr;
std::int64_t ReexecutionTest::frames_ = 0;

TEST_F(ReexecutionTest, TheSimulatedMatchIsRecorded) {
  const auto log = MatchLogReader::open(path());
  EXPECT_EQ(frames_, static_cast<std::int64_t>(kDurationS * 60));
  EXPECT_EQ(log.frame_count(), frames_);
  EXPECT_EQ(strategy_teams(log.metadata()), (std::vector{TeamColor::Yellow, TeamColor::Blue}));
  // The rules' sides: yellow on +x in the first half, and both change ends at half time.
  EXPECT_EQ(recorded_sides(log.metadata(), TeamColor::Yellow), (TeamSides{true, true}));
  EXPECT_EQ(recorded_sides(log.metadata(), TeamColor::Blue), (TeamSides{false, true}));
  // Two halves of 10 s: verify (below) re-executes both teams across the change of ends.
  bool second_half = false;
  for (const auto& [frame, command] : log.referee_commands())
    second_half |= command.half == Half::Second && frame == 600;
  EXPECT_TRUE(second_half);
}

TEST_F(ReexecutionTest, RefereeAtIsTheLastCommandSentAtOrBefore) {
  const auto log = MatchLogReader::open(path());
  const auto inputs = RecordedInputs::load(log);
  EXPECT_EQ(static_cast<std::int64_t>(inputs.frames().size()), frames_);
  EXPECT_EQ(inputs.missing_frames(), 0);
  const auto commands = log.referee_commands();
  ASSERT_GE(commands.size(), 2u);
  EXPECT_EQ(inputs.referee_at(-1), RefereeCommand{});  // HALT before the first
  for (std::size_t i = 0; i + 1 < commands.size(); ++i) {
    EXPECT_EQ(inputs.referee_at(commands[i].first), commands[i].second);
    EXPECT_EQ(inputs.referee_at(commands[i + 1].first - 1), commands[i].second);
    EXPECT_EQ(inputs.referee_at(commands[i].first), log.referee_at(commands[i].first));
  }
}

TEST_F(ReexecutionTest, VerifyPassesOnTheLogAsWritten) {
  const auto log = MatchLogReader::open(path());
  const auto r = verify(log, RecordedInputs::load(log));
  EXPECT_FALSE(r.first) << "frame " << r.first->frame << ": " << r.first->difference.what;
  EXPECT_EQ(r.frames_checked, 2 * frames_);
  EXPECT_EQ(r.frames_replayed, frames_);
  EXPECT_EQ(r.traces_missing, 0);
  EXPECT_TRUE(r.unverified.empty()) << r.unverified.front();
  EXPECT_TRUE(r.ok());
}

// A verification that compared nothing is no verification: every frame gone, the log still
// opens (metadata, traces), and verify says why it could not check.
TEST_F(ReexecutionTest, VerifyOfALogWithoutFramesIsNotOk) {
  const std::string file = copy("no_frames.vsslog");
  sql_rows(file, "DELETE FROM frames");
  const auto log = MatchLogReader::open(file);
  const auto r = verify(log, RecordedInputs::load(log));
  EXPECT_FALSE(r.first);
  EXPECT_EQ(r.frames_checked, 0);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.unverified.size(), 2u);
  EXPECT_EQ(r.unverified[0],
            "yellow: no decision compared, the log holds no complete frame (a frame row with the "
            "trace of every traced team)");
  EXPECT_EQ(r.unverified[1].substr(0, 6), "blue: ");
}

// Blue's ticks lost, its meta traced.blue left: every frame is incomplete without them, and the
// log says that it should hold them.
TEST_F(ReexecutionTest, VerifyOfATeamAnnouncedWithoutTracesIsNotOk) {
  const std::string file = copy("no_blue.vsslog");
  sql_rows(file,
           "DELETE FROM ticks WHERE team = " + std::to_string(static_cast<int>(TeamColor::Blue)));
  const auto log = MatchLogReader::open(file);
  EXPECT_TRUE(log.traced(TeamColor::Blue));
  EXPECT_EQ(log.trace_count(TeamColor::Blue), 0);
  const auto r = verify(log, RecordedInputs::load(log));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.frames_checked, 0);
  EXPECT_THAT(r.unverified,
              ::testing::Contains("blue: the log announces blue's traces (meta traced.blue) but "
                                  "holds none"));
  EXPECT_EQ(r.unverified.size(), 2u);  // and yellow, with no complete frame, checked nothing
}

// Without the meta key too, yellow's frames are complete and verify; blue, a strategy team the
// log holds nothing of, is not verified, and the result says so rather than "ok".
TEST_F(ReexecutionTest, VerifyOfAStrategyTeamWithoutTracesIsNotOk) {
  const std::string file = copy("blue_gone.vsslog");
  sql_rows(file,
           "DELETE FROM ticks WHERE team = " + std::to_string(static_cast<int>(TeamColor::Blue)) +
               "; DELETE FROM meta WHERE key = 'traced.blue'");
  const auto log = MatchLogReader::open(file);
  EXPECT_FALSE(log.traced(TeamColor::Blue));
  const auto r = verify(log, RecordedInputs::load(log));
  EXPECT_FALSE(r.first);
  EXPECT_EQ(r.frames_checked, frames_);  // yellow's
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.unverified,
            (std::vector<std::string>{"blue: the log holds no blue trace to compare"}));
}

TEST_F(ReexecutionTest, VerifyNamesTheFrameOfAChangedRefereeCommand) {
  const std::string file = copy("referee.vsslog");
  std::int64_t frame = -1;
  {
    const auto log = MatchLogReader::open(file);
    for (const auto& [f, c] : log.referee_commands())
      if (c.foul == Foul::GameOn && f > 0) {
        frame = f;
        break;
      }
  }
  ASSERT_GT(frame, 0) << "the match has no GAME_ON";
  // HALT instead of GAME_ON: every robot stops, so the very first re-executed tick differs.
  sql(file, "UPDATE referee SET foul = 'HALT' WHERE frame = " + std::to_string(frame));
  const auto log = MatchLogReader::open(file);
  EXPECT_TRUE(log.damage().empty());
  EXPECT_EQ(log.referee_at(frame).foul, Foul::Halt);
  const auto r = verify(log, RecordedInputs::load(log));
  ASSERT_TRUE(r.first);
  EXPECT_EQ(r.first->frame, frame);
  EXPECT_FALSE(r.first->difference.what.empty());
}

TEST_F(ReexecutionTest, VerifyNamesTheFrameAndRobotOfAChangedRole) {
  const std::string file = copy("role.vsslog");
  const std::int64_t frame = 300;
  const std::int64_t id = frame * 2 + static_cast<int>(TeamColor::Blue);
  std::int64_t robot = -1;
  {
    const auto log = MatchLogReader::open(file);
    const auto t = log.trace(TeamColor::Blue, frame);
    ASSERT_TRUE(t);
    robot = t->robots.at(0).robot_id;
  }
  sql(file, "UPDATE ticks SET role0 = (role0 + 1) % 3 WHERE id = " + std::to_string(id));
  const auto log = MatchLogReader::open(file);
  EXPECT_TRUE(log.damage().empty());
  const auto r = verify(log, RecordedInputs::load(log));
  ASSERT_TRUE(r.first);
  EXPECT_EQ(r.first->frame, frame);
  EXPECT_EQ(r.first->team, TeamColor::Blue);
  EXPECT_EQ(r.first->difference.robot_id, robot);
}

TEST_F(ReexecutionTest, DiffWithTheRecordedConfigurationFindsNothing) {
  const auto log = MatchLogReader::open(path());
  const auto inputs = RecordedInputs::load(log);
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    const auto d = diff(log, inputs, team, recorded_config(log.metadata(), team), clock_);
    EXPECT_EQ(d.frames_compared, frames_);
    EXPECT_EQ(d.frames_different, 0);
    EXPECT_TRUE(d.ranges.empty());
  }
}

TEST_F(ReexecutionTest, DiffWithAChangedTreeParameterReportsFrames) {
  const auto log = MatchLogReader::open(path());
  const auto inputs = RecordedInputs::load(log);
  ConfigFiles files = find_team(log.metadata(), TeamColor::Yellow)->config_files;
  // No ball is ever that far from the own goal: the goalkeeper stops centring itself.
  apply_override(files, "nodes.BallFar.distance_m=1.5");
  const auto config = std::make_shared<const TeamConfig>(
      team_config_from_files(files, "test", log.metadata().field));
  const auto d = diff(log, inputs, TeamColor::Yellow, config, clock_);
  EXPECT_EQ(d.frames_compared, frames_);
  EXPECT_GT(d.frames_different, 0);
  ASSERT_FALSE(d.ranges.empty());
  std::int64_t in_ranges = 0;
  for (std::size_t i = 0; i < d.ranges.size(); ++i) {
    EXPECT_LE(d.ranges[i].first_frame, d.ranges[i].last_frame);
    if (i > 0) {
      EXPECT_GT(d.ranges[i].first_frame, d.ranges[i - 1].last_frame + 1);
    }
    EXPECT_FALSE(d.ranges[i].first.what.empty());
    in_ranges += d.ranges[i].last_frame - d.ranges[i].first_frame + 1;
  }
  EXPECT_EQ(in_ranges, d.frames_different);
  EXPECT_LE(d.node_status_changes, d.frames_different);
  EXPECT_GT(d.node_status_changes + d.command_changes + d.role_changes, 0);
}

// The robots of the recorded frames moved by the recorded commands, so a re-execution that
// decides otherwise (diff's other configuration, a warm start not yet settled) predicts them by
// those, and its world stays the record's: the difference stays in the frames it decided
// otherwise instead of shifting the measured delay and every prediction after them.
TEST_F(ReexecutionTest, AReexecutionThatDecidesOtherwiseSeesTheRecordedWorld) {
  const auto log = MatchLogReader::open(path());
  const auto inputs = RecordedInputs::load(log);
  ConfigFiles files = find_team(log.metadata(), TeamColor::Yellow)->config_files;
  apply_override(files, "nodes.BallFar.distance_m=1.5");  // the goalkeeper stops centring
  const auto changed = std::make_shared<const TeamConfig>(
      team_config_from_files(files, "test", log.metadata().field));
  Reexecution as_recorded(log.metadata(), TeamColor::Yellow, nullptr, false, clock_);
  Reexecution otherwise(log.metadata(), TeamColor::Yellow, changed, false, clock_);
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  int commands_differ = 0, worlds_differ = 0;
  for (const Frame& f : inputs.frames()) {
    const auto recorded = log.trace(TeamColor::Yellow, f.number);
    ASSERT_TRUE(recorded);
    const RefereeCommand referee = inputs.referee_at(f.number);
    const TickTrace& a = as_recorded.tick(f, referee, &*recorded);
    const TickTrace& b = otherwise.tick(f, referee, &*recorded);
    ASSERT_EQ(a.robots.size(), b.robots.size());
    for (std::size_t i = 0; i < a.robots.size(); ++i)
      commands_differ += !(a.robots[i].command == b.robots[i].command);
    const WorldModel& x = as_recorded.team().world_model();
    const WorldModel& y = otherwise.team().world_model();
    bool same = x.horizon_frames() == y.horizon_frames() &&
                x.state().allies.size() == y.state().allies.size();
    for (std::size_t i = 0; same && i < x.state().allies.size(); ++i) {
      const RobotState& p = x.state().allies[i];
      const RobotState& q = y.state().allies[i];
      same = p.present == q.present && bits(p.pose.position_m.x) == bits(q.pose.position_m.x) &&
             bits(p.pose.position_m.y) == bits(q.pose.position_m.y) &&
             bits(p.pose.heading_rad) == bits(q.pose.heading_rad) &&
             bits(p.velocity_mps.x) == bits(q.velocity_mps.x) &&
             bits(p.velocity_mps.y) == bits(q.velocity_mps.y);
    }
    worlds_differ += !same;
  }
  EXPECT_GT(commands_differ, 100);  // the change decides otherwise
  EXPECT_EQ(worlds_differ, 0);
}

TEST_F(ReexecutionTest, RegeneratedRrtTreesHaveTheRecordedSize) {
  const auto log = MatchLogReader::open(path());
  // The first frame with an RRT call that grew a tree (a call whose start sees its goal grows
  // none), and one later on (world model and coach have state).
  std::vector<std::pair<TeamColor, std::int64_t>> wanted;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    std::vector<std::int64_t> with_calls;
    log.for_each_trace(team, [&](const TickTrace& t) {
      bool grown = false;
      for (const RobotTrace& r : t.robots)
        for (const RrtCall& c : r.rrt_calls) grown = grown || c.tree_vertices > 0;
      if (grown) with_calls.push_back(t.frame_number);
    });
    ASSERT_FALSE(with_calls.empty()) << to_string(team) << " grew no RRT tree";
    wanted.emplace_back(team, with_calls.front());
    wanted.emplace_back(team, with_calls[with_calls.size() * 3 / 4]);
  }
  for (const auto& [team, frame] : wanted) {
    SCOPED_TRACE(std::string(to_string(team)) + " frame " + std::to_string(frame));
    const auto recorded = log.trace(team, frame);
    const auto regenerated = regenerate(log, team, frame, clock_);
    ASSERT_TRUE(recorded && regenerated);
    EXPECT_FALSE(first_difference(*recorded, *regenerated));
    int trees = 0;
    for (std::size_t i = 0; i < recorded->robots.size(); ++i) {
      const auto& rec = recorded->robots[i].rrt_calls;
      const auto& reg = regenerated->robots[i].rrt_calls;
      ASSERT_EQ(rec.size(), reg.size());
      for (std::size_t c = 0; c < rec.size(); ++c) {
        EXPECT_TRUE(rec[c].tree_vertex_m.empty());  // the log does not store them
        if (rec[c].tree_vertices > 0) ++trees;
        EXPECT_EQ(static_cast<std::int32_t>(reg[c].tree_vertex_m.size()), rec[c].tree_vertices);
        EXPECT_EQ(static_cast<std::int32_t>(reg[c].tree_edge.size()), rec[c].tree_edges);
      }
    }
    EXPECT_GT(trees, 0);
  }
  EXPECT_FALSE(regenerate(log, TeamColor::Yellow, frames_ + 5, clock_));
}

TEST(WarmStartFrame, BeginsBeforeTheCommandInForceAndTheLastSetPiece) {
  auto command = [](Foul foul, double timestamp_s = 0.0) {
    RefereeCommand c;
    c.foul = foul;
    c.timestamp_s = timestamp_s;
    return c;
  };
  const std::vector<std::pair<std::int64_t, RefereeCommand>> referee = {
      {0, command(Foul::Kickoff)},     {30, command(Foul::GameOn)},
      {1000, command(Foul::FreeBall)}, {1030, command(Foul::Stop)},
      {1060, command(Foul::GameOn)},   {1100, command(Foul::GameOn, 7.0)},  // sent again
      {9000, command(Foul::Stop)}};
  // Long after the last set piece: the settling time decides.
  EXPECT_EQ(warm_start_frame(referee, 5000, 120), 1000);
  EXPECT_EQ(warm_start_frame(referee, 900, 120), 0);     // the kickoff is the last set piece
  EXPECT_EQ(warm_start_frame(referee, 1045, 120), 925);  // settling reaches further back
  EXPECT_EQ(warm_start_frame(referee, 1100, 20), 1000);  // a repeat is not a new command
  EXPECT_EQ(warm_start_frame(referee, 9100, 50), 1000);  // STOP in force, FREE_BALL before
  EXPECT_EQ(warm_start_frame({}, 500, 120), 380);
}

// Frames late in the match whose robots grew RRT trees, for the warm start to begin after the
// first frame.
std::vector<std::int64_t> late_frames_with_trees(const MatchLogReader& log, TeamColor team) {
  std::vector<std::int64_t> out;
  log.for_each_trace(team, [&](const TickTrace& t) {
    if (warm_start_frame(log.referee_commands(), t.frame_number) <= 60) return;
    for (const RobotTrace& r : t.robots)
      for (const RrtCall& c : r.rrt_calls)
        if (c.tree_vertices > 0 && (out.empty() || out.back() != t.frame_number))
          out.push_back(t.frame_number);
  });
  return out;
}

TEST_F(ReexecutionTest, AWarmStartRegeneratesTheTreesOfTheWholeReexecution) {
  const auto log = MatchLogReader::open(path());
  int warm = 0;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    const auto frames = late_frames_with_trees(log, team);
    ASSERT_GE(frames.size(), 3u) << to_string(team);
    for (std::int64_t frame : {frames.front(), frames[frames.size() / 2], frames.back()}) {
      SCOPED_TRACE(std::string(to_string(team)) + " frame " + std::to_string(frame));
      const auto fast = regenerate_at(path(), team, frame, clock_);
      const auto full = regenerate(log, team, frame, clock_);
      ASSERT_TRUE(fast && full);
      const std::int64_t quick = quick_start_frames({}, *recorded_config(log.metadata(), team));
      const std::int64_t safe = warm_start_frame(log.referee_commands(), frame, quick);
      const std::int64_t further = WarmStartSettings{}.quick_when_further_than;
      EXPECT_TRUE(fast->from_frame == safe ||
                  (fast->from_frame == frame - quick && safe < frame - quick - further))
          << fast->from_frame;
      EXPECT_TRUE(fast->warm);
      EXPECT_EQ(fast->frames_ticked, frame - fast->from_frame + 1);
      warm += fast->warm;
      EXPECT_FALSE(first_difference(*full, fast->trace));
      ASSERT_EQ(fast->trace.robots.size(), full->robots.size());
      for (std::size_t i = 0; i < full->robots.size(); ++i) {
        const auto& a = full->robots[i].rrt_calls;
        const auto& b = fast->trace.robots[i].rrt_calls;
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t c = 0; c < a.size(); ++c) {
          EXPECT_EQ(a[c].tree_vertex_m, b[c].tree_vertex_m);
          EXPECT_EQ(a[c].tree_edge, b[c].tree_edge);
        }
      }
    }
  }
  EXPECT_EQ(warm, 6);
  EXPECT_FALSE(regenerate_at(path(), TeamColor::Yellow, frames_ + 5, clock_));
}

// A recorded configuration is checked like a user's: a min_role_time_s far out of its range, with
// which the warm start's look-back (min_role_time_s x 120 frames before the start) once overflowed
// (found by UBSan), is refused naming the key, before any frame arithmetic.
TEST_F(ReexecutionTest, ARecordedConfigurationOutOfRangeIsRefusedBeforeAWarmStart) {
  for (const char* value : {"-1e18", "1e300"}) {
    SCOPED_TRACE(value);
    const std::string file = copy("min_role_time.vsslog");
    sql(file,
        std::string("UPDATE config_files SET text = json_set(text, '$.coach.min_role_time_s', ") +
            value + ") WHERE team = 1 AND name = 'strategy.json'");
    try {
      regenerate_at(file, TeamColor::Yellow, 300, clock_);
      ADD_FAILURE() << "the configuration was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("min_role_time_s")) << e.what();
    }
  }
}

// A start two seconds before the frame, even when the referee's last command began earlier, if
// its decisions check out against the record (here they do: the commands' timing matters only
// to the restart of a set piece).
TEST_F(ReexecutionTest, AQuickWarmStartIsTriedFirstAndChecked) {
  const auto log = MatchLogReader::open(path());
  int quick = 0;
  for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
    const auto frames = late_frames_with_trees(log, team);
    ASSERT_FALSE(frames.empty());
    const std::int64_t frame = frames.back();
    const std::int64_t before =
        quick_start_frames({120, 0}, *recorded_config(log.metadata(), team));
    ASSERT_LT(warm_start_frame(log.referee_commands(), frame), frame - before);
    const auto r = regenerate_at(path(), team, frame, clock_, {120, 0});
    const auto full = regenerate(log, team, frame, clock_);
    ASSERT_TRUE(r && full);
    EXPECT_TRUE(r->warm);
    quick += r->from_frame == frame - before;
    EXPECT_FALSE(first_difference(*full, r->trace));
    for (std::size_t i = 0; i < full->robots.size(); ++i)
      for (std::size_t c = 0; c < full->robots[i].rrt_calls.size(); ++c)
        EXPECT_EQ(full->robots[i].rrt_calls[c].tree_vertex_m,
                  r->trace.robots[i].rrt_calls[c].tree_vertex_m);
  }
  EXPECT_EQ(quick, 2);
}

TEST_F(ReexecutionTest, WithoutTheTraceBeforeTheWarmStartItReexecutesFromTheFirstFrame) {
  const std::string file = copy("gap.vsslog");
  std::int64_t frame = -1, quick = -1, safe = -1;
  {
    const auto log = MatchLogReader::open(file);
    const auto frames = late_frames_with_trees(log, TeamColor::Yellow);
    ASSERT_FALSE(frames.empty());
    frame = frames.back();
    quick = frame - quick_start_frames({}, *recorded_config(log.metadata(), TeamColor::Yellow));
    safe = warm_start_frame(log.referee_commands(), frame, frame - quick);
  }
  // The coach's roles before each warm start (the quick one and the safe one) are unknown
  // without the trace before it.
  for (const std::int64_t from : std::set<std::int64_t>{quick, safe})
    if (from > 0)
      sql(file, "DELETE FROM ticks WHERE id = " +
                    std::to_string((from - 1) * 2 + static_cast<int>(TeamColor::Yellow)));
  const auto r = regenerate_at(file, TeamColor::Yellow, frame, clock_);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->warm);
  EXPECT_EQ(r->from_frame, 0);
  EXPECT_EQ(r->frames_ticked, frame + 1);
  const auto log = MatchLogReader::open(file);
  EXPECT_FALSE(first_difference(*log.trace(TeamColor::Yellow, frame), r->trace));
}

TEST_F(ReexecutionTest, AReaderOnAWindowHoldsOnlyItsFrames) {
  const auto log = MatchLogReader::open(path(), ReadWindow{100, 199});
  EXPECT_EQ(log.first_frame(), 100);
  EXPECT_EQ(log.last_frame(), 199);
  EXPECT_EQ(log.frame_count(), 100);
  EXPECT_FALSE(log.frame(99));
  EXPECT_FALSE(log.trace(TeamColor::Blue, 200));
  const auto whole = MatchLogReader::open(path());
  const auto part = log.trace(TeamColor::Blue, 150), all = whole.trace(TeamColor::Blue, 150);
  ASSERT_TRUE(part && all);
  EXPECT_FALSE(first_difference(*all, *part));
  EXPECT_EQ(part->total_ns, all->total_ns);
  EXPECT_EQ(log.referee_commands(), whole.referee_commands());
  int n = 0;
  log.for_each_trace(TeamColor::Yellow, [&](const TickTrace&) { ++n; });
  EXPECT_EQ(n, 100);
  EXPECT_TRUE(log.damage().empty());
}

// The inspection model (replay/frame_inspection.h): one frame with every node named by its path,
// the executing leaf, and the RRT trees regenerated at their recorded sizes; its JSON and text
// renderings carry the same facts.
TEST_F(ReexecutionTest, AFrameInspectionHoldsTheTreesNodesAndRegeneratedRrtTrees) {
  const auto log = MatchLogReader::open(path());
  const FrameInspector inspector(log);
  // The first frame after the kick-off whose yellow ticks grew an RRT tree.
  std::int64_t frame = -1;
  log.for_each_trace(TeamColor::Yellow, [&](const TickTrace& t) {
    for (const RobotTrace& r : t.robots)
      for (const RrtCall& c : r.rrt_calls)
        if (frame < 0 && c.tree_vertices > 0) frame = t.frame_number;
  });
  ASSERT_GE(frame, 0) << "no RRT call grew a tree in the whole match";
  InspectionRequest request;
  request.regenerate_trees = true;
  const FrameInspection f = inspector.inspect(frame, request);
  EXPECT_EQ(f.frame, frame);
  ASSERT_EQ(f.teams.size(), 2u);
  EXPECT_TRUE(f.trees_match);
  const TeamInspection& yellow = f.teams[0];
  EXPECT_EQ(yellow.color, TeamColor::Yellow);
  EXPECT_TRUE(yellow.runs_strategy);
  ASSERT_TRUE(yellow.regenerated.has_value());
  EXPECT_LE(yellow.regenerated->from_frame, frame);
  ASSERT_EQ(yellow.robots.size(), 3u);
  std::size_t trees = 0;
  for (const RobotInspection& r : yellow.robots) {
    ASSERT_NE(r.tree, nullptr);
    EXPECT_EQ(r.nodes.size(), r.trace.nodes.size());
    for (const NodeInspection& n : r.nodes) EXPECT_FALSE(n.path.empty());
    EXPECT_EQ(r.nodes.size() + r.not_ticked.size(), r.tree->size());
    if (r.trace.present) {
      EXPECT_TRUE(r.executing_leaf.has_value());
    }
    for (const RrtInspection& c : r.rrt) {
      ASSERT_TRUE(c.regenerated.has_value());
      EXPECT_TRUE(c.matches_recorded());
      trees += c.regenerated->tree_vertex_m.size() > 0;
    }
  }
  EXPECT_GE(trees, 1u);

  const std::string json = inspection_json(f, 0.5);
  EXPECT_NE(json.find("\"frame\":" + std::to_string(frame)), std::string::npos);
  EXPECT_NE(json.find("\"vertex_m\":[["), std::string::npos);
  EXPECT_NE(json.find("\"trees_match\":true"), std::string::npos);
  const std::string text = inspection_text(f);
  EXPECT_NE(text.find("equals the recorded size"), std::string::npos);
  EXPECT_EQ(text.find("DIFFERS"), std::string::npos);

  // Without regeneration nothing is re-executed, and one robot can be asked for alone.
  request.regenerate_trees = false;
  request.teams = {TeamColor::Blue};
  request.robot = 1;
  const FrameInspection quick = inspector.inspect(frame, request);
  ASSERT_EQ(quick.teams.size(), 1u);
  EXPECT_FALSE(quick.teams[0].regenerated.has_value());
  ASSERT_EQ(quick.teams[0].robots.size(), 1u);
  EXPECT_EQ(quick.teams[0].robots[0].trace.robot_id, 1);
  for (const RrtInspection& c : quick.teams[0].robots[0].rrt) EXPECT_FALSE(c.regenerated);
  EXPECT_THROW(inspector.inspect(frames_ + 100), std::runtime_error);
}

// The summary `vsss replay info` prints: a damaged final score is no score, never an exception.
TEST_F(ReexecutionTest, TheLogSummaryCountsTracesAndSurvivesADamagedScore) {
  const auto log = MatchLogReader::open(path());
  const LogSummary s = summarize_log(log);
  EXPECT_EQ(s.frames, frames_);
  ASSERT_TRUE(s.score.has_value());
  EXPECT_EQ(s.traces.at(TeamColor::Yellow).traces, frames_);
  EXPECT_EQ(s.traces.at(TeamColor::Blue).traces, frames_);
  EXPECT_NE(log_summary_json(s).find("\"score\":{\"yellow\":"), std::string::npos);

  const std::string damaged = copy("damaged_score.vsslog");
  sql(damaged, "UPDATE meta SET value = '2x' WHERE key = 'final.score_yellow'");
  const auto d = MatchLogReader::open(damaged);
  EXPECT_FALSE(recorded_final_score(d).has_value());
  const LogSummary ds = summarize_log(d);
  EXPECT_FALSE(ds.score.has_value());
  EXPECT_NE(log_summary_json(ds).find("\"score\":null"), std::string::npos);
  EXPECT_EQ(log_summary_text(ds).find("score:"), std::string::npos);
}

}  // namespace
}  // namespace vsss::replay
