// What is written is what is read back: frames (operator==, and bit-exact with NaN and -0.0),
// traces field by field, referee commands, events, latency, final values.
#include <cmath>
#include <limits>

#include "tests/replay/log/log_test_util.h"

namespace vsss::replay::test {
namespace {

TEST(MatchLogRoundTrip, FramesTracesRefereeEventsLatency) {
  TempDir dir;
  const std::string path = dir.file("match.vsslog");
  SyntheticMatch match({.seed = 7});
  std::vector<Frame> frames;
  std::vector<TickTrace> traces[2];
  std::vector<std::pair<std::int64_t, RefereeCommand>> referee;
  std::vector<MatchEvent> events;
  std::vector<LatencySample> latency;
  {
    MatchLogWriter writer(path, match.metadata());
    for (int i = 0; i < 900; ++i) {
      Frame f = match.next_frame();
      writer.add_frame(f);
      if (i % 150 == 0) {
        RefereeCommand c;
        c.foul = i == 0 ? Foul::Kickoff : (i / 150) % 2 ? Foul::GameOn : Foul::FreeBall;
        c.team = (i / 150) % 3 == 0 ? TeamColor::Blue : TeamColor::None;
        c.quadrant = c.foul == Foul::FreeBall ? Quadrant::Q3 : Quadrant::None;
        c.timestamp_s = f.time_s + 0.001;
        c.half = i < 450 ? Half::First : Half::Second;
        writer.add_referee(f.number, c);
        referee.emplace_back(f.number, c);
      }
      for (auto team : {TeamColor::Blue, TeamColor::Yellow}) {
        TickTrace t = match.trace(team);
        // A tree the caller asked for is not stored: the reader gives none back.
        if (i == 10 && !t.robots[0].rrt_calls.empty()) {
          t.robots[0].rrt_calls[0].tree_vertex_m = {{0.1, 0.2}, {0.3, 0.4}};
          t.robots[0].rrt_calls[0].tree_edge = {{0, 1}};
        }
        traces[static_cast<int>(team)].push_back(t);
        writer.add_trace(team, std::move(t));
        const LatencySample l{team, f.number, 1'500'000 + i * 10, i % 97 == 0 ? 1 : 0};
        writer.add_latency(team, l.frame, l.arrival_to_command_ns, l.frames_skipped);
        latency.push_back(l);
      }
      if (i % 200 == 199) {
        MatchEvent e{f.number, f.time_s, "goal", TeamColor::Yellow, 2, "1-0", "shot from 0.4 m"};
        writer.add_event(e);
        events.push_back(e);
      }
      frames.push_back(std::move(f));
    }
    writer.set_final("score", "4-0");
    writer.close();
    writer.close();  // idempotent
  }
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));

  const auto reader = MatchLogReader::open(path);
  EXPECT_TRUE(reader.damage().empty()) << reader.damage().front();
  EXPECT_EQ(reader.frame_count(), 900);
  EXPECT_EQ(reader.first_frame(), 0);
  EXPECT_EQ(reader.last_frame(), 899);
  for (const auto& f : frames) {
    const auto got = reader.frame(f.number);
    ASSERT_TRUE(got);
    EXPECT_EQ(*got, f);
  }
  for (auto team : {TeamColor::Blue, TeamColor::Yellow}) {
    for (const auto& t : traces[static_cast<int>(team)]) {
      const auto got = reader.trace(team, t.frame_number);
      ASSERT_TRUE(got);
      expect_same_trace(t, *got);
    }
  }
  EXPECT_FALSE(reader.frame(900));
  EXPECT_FALSE(reader.trace(TeamColor::Blue, -1));
  EXPECT_FALSE(reader.trace(TeamColor::None, 3));

  std::size_t n = 0;
  reader.for_each_frame([&](const Frame& f) { EXPECT_EQ(f, frames[n++]); });
  EXPECT_EQ(n, frames.size());
  for (auto team : {TeamColor::Blue, TeamColor::Yellow}) {
    n = 0;
    reader.for_each_trace(team, [&](const TickTrace& t) {
      ASSERT_LT(n, traces[static_cast<int>(team)].size());
      expect_same_trace(traces[static_cast<int>(team)][n++], t);
    });
    EXPECT_EQ(n, traces[static_cast<int>(team)].size());
  }

  EXPECT_EQ(reader.referee_commands(), referee);
  EXPECT_EQ(reader.referee_at(-5), RefereeCommand{});
  EXPECT_EQ(reader.referee_at(0), referee[0].second);
  EXPECT_EQ(reader.referee_at(149), referee[0].second);
  EXPECT_EQ(reader.referee_at(150), referee[1].second);
  EXPECT_EQ(reader.referee_at(100000), referee.back().second);
  EXPECT_EQ(reader.events(), events);

  std::vector<LatencySample> blue, yellow;
  for (const auto& l : latency) (l.team == TeamColor::Blue ? blue : yellow).push_back(l);
  EXPECT_EQ(reader.latency(TeamColor::Blue), blue);
  EXPECT_EQ(reader.latency(TeamColor::Yellow), yellow);
  EXPECT_EQ(reader.final_value("score"), "4-0");
  EXPECT_EQ(reader.final_value("nothing"), "");
  EXPECT_TRUE(reader.damage().empty());
}

// -0.0, NaN, infinities, lost robots, robots beyond the three column slots, a sixth robot in a
// frame: all come back bit for bit.
TEST(MatchLogRoundTrip, AwkwardValuesBitExact) {
  TempDir dir;
  const std::string path = dir.file("edge.vsslog");
  const WrittenMatch w =
      write_synthetic_match(path, 1200, {.seed = 11, .robots_per_team = 3, .edge_cases = true});
  const auto reader = MatchLogReader::open(path);
  EXPECT_TRUE(reader.damage().empty());
  ASSERT_EQ(reader.last_frame(), 1199);
  int nan_frames = 0, extra_robot_traces = 0;
  for (const auto& f : w.frames) {
    const auto got = reader.frame(f.number);
    ASSERT_TRUE(got);
    expect_same_frame(f, *got);
    nan_frames += std::isnan(f.ball.velocity_mps.y);
  }
  for (int team = 0; team < 2; ++team) {
    for (const auto& t : w.traces[team]) {
      const auto got = reader.trace(static_cast<TeamColor>(team), t.frame_number);
      ASSERT_TRUE(got);
      expect_same_trace(t, *got);
      extra_robot_traces += t.robots.size() > 3;
    }
  }
  // The generator really produced the awkward cases.
  EXPECT_GT(nan_frames, 0);
  EXPECT_GT(extra_robot_traces, 0);
}

Frame frame_number(std::int64_t n) {
  Frame f;
  f.number = n;
  return f;
}

TickTrace trace_of_frame(std::int64_t n) {
  TickTrace t;
  t.frame_number = n;
  return t;
}

TEST(MatchLogRoundTrip, EmptyTraceAndFrame) {
  TempDir dir;
  const std::string path = dir.file("empty.vsslog");
  {
    MatchLogWriter writer(path, {});
    Frame f;
    f.number = 5;
    writer.add_frame(f);
    TickTrace t;
    t.frame_number = 5;
    writer.add_trace(TeamColor::Yellow, t);
  }
  const auto reader = MatchLogReader::open(path);
  EXPECT_EQ(reader.first_frame(), 5);
  EXPECT_EQ(reader.last_frame(), 5);
  EXPECT_EQ(reader.frame_count(), 1);
  EXPECT_EQ(reader.frame(5), frame_number(5));
  const auto t = reader.trace(TeamColor::Yellow, 5);
  ASSERT_TRUE(t);
  expect_same_trace(trace_of_frame(5), *t);
  EXPECT_FALSE(reader.trace(TeamColor::Blue, 5));
}

TEST(MatchLogRoundTrip, ReplacedTraceKeepsOnlyItsOwnSwitches) {
  TempDir dir;
  const std::string path = dir.file("replace.vsslog");
  TickTrace first = trace_of_frame(0);
  first.switches.push_back({0, Role::Main, Role::Goalkeeper, "first", {}});
  TickTrace second = trace_of_frame(0);
  second.switches.push_back({1, Role::Assistant, Role::Main, "second", {}});
  {
    MatchLogWriter writer(path, {});
    writer.add_frame(Frame{});
    writer.add_trace(TeamColor::Blue, first);
    writer.add_trace(TeamColor::Blue, second);
  }
  const auto reader = MatchLogReader::open(path);
  const auto t = reader.trace(TeamColor::Blue, 0);
  ASSERT_TRUE(t);
  expect_same_trace(second, *t);
}

// A trace beyond the format's limits (here 300 robots) is left out, the recording goes on, and
// the reader says so.
TEST(MatchLogWriterApi, AbsurdItemIsDroppedNotFatal) {
  TempDir dir;
  const std::string path = dir.file("absurd.vsslog");
  {
    MatchLogWriter writer(path, {});
    for (int i = 0; i < 3; ++i) {
      writer.add_frame(frame_number(i));
      TickTrace t = trace_of_frame(i);
      if (i == 1) t.robots.resize(300);
      writer.add_trace(TeamColor::Blue, t);
    }
    writer.close();
  }
  const auto reader = MatchLogReader::open(path);
  EXPECT_TRUE(reader.trace(TeamColor::Blue, 0));
  EXPECT_FALSE(reader.trace(TeamColor::Blue, 1));
  EXPECT_TRUE(reader.trace(TeamColor::Blue, 2));
  ASSERT_EQ(reader.damage().size(), 1u);
  EXPECT_NE(reader.damage()[0].find("1 item(s)"), std::string::npos) << reader.damage()[0];
}

TEST(MatchLogWriterApi, RejectsBadTeamAndAddAfterClose) {
  TempDir dir;
  MatchLogWriter writer(dir.file("api.vsslog"), {});
  EXPECT_THROW(writer.add_trace(TeamColor::None, {}), std::invalid_argument);
  EXPECT_THROW(writer.add_latency(TeamColor::None, 0, 1, 0), std::invalid_argument);
  writer.close();
  EXPECT_THROW(writer.add_frame(Frame{}), std::logic_error);
  EXPECT_EQ(writer.pending(), 0u);
}

TEST(MatchLogWriterApi, UnwritablePathThrowsNamingIt) {
  const std::string path = "/nonexistent-dir-for-vsss/match.vsslog";
  try {
    MatchLogWriter writer(path, {});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsss::replay::test
