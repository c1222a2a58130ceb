// `vsss view --follow` (view/followed_log.h) on a log being written: frames committed after the
// viewer loaded the log are served, with their switches and tick times in the timeline, through
// a reload of the whole log and after it; a long poll returns as soon as a new frame is there.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/team/team_config.h"
#include "replay/inspection_json.h"
#include "replay/match_log_writer.h"
#include "tests/support/observations.h"
#include "tests/support/temp_dir.h"
#include "view/view.h"

namespace vsss::view {
namespace {

using nlohmann::json;

// Frames 0, 1, ... with one yellow robot, a tick of (frame) microseconds, and a role switch
// at every frame that is a multiple of 50 past 0.
class StagedRecording {
 public:
  explicit StagedRecording(const std::string& path) {
    const TeamConfig config = load_team_config("config");
    replay::MatchMetadata meta;
    meta.source = "live";
    meta.teams.push_back(
        {TeamColor::Yellow, "vsss (config)", TeamKind::strategy(), true, config.files});
    replay::LogWriterOptions options;
    options.readable_while_recording = true;  // as live play writes it
    writer_ = std::make_unique<replay::MatchLogWriter>(path, meta, options);
  }
  void record_to(int last) {
    for (; next_ <= last; ++next_) {
      Frame frame;
      frame.number = next_;
      frame.time_s = next_ / 60.0;
      frame.ball.seen = true;
      frame.ball.position_m = {0.001 * next_, 0.0};
      frame.yellow.push_back(test::seen_robot(0, {-0.5, 0.0}, 0.0));
      writer_->add_frame(frame);
      if (next_ == 0) writer_->add_referee(0, RefereeCommand{Foul::GameOn});
      TickTrace t;
      t.frame_number = next_;
      t.time_s = frame.time_s;
      t.total_ns = 1000LL * next_;
      RobotTrace r;
      r.robot_id = 0;
      r.role = (next_ / 50) % 2 ? Role::Main : Role::Assistant;
      r.root_status = bt::Status::Running;
      t.robots.push_back(r);
      if (next_ > 0 && next_ % 50 == 0)
        t.switches.push_back({0,
                              (next_ / 50) % 2 ? Role::Assistant : Role::Main,
                              r.role,
                              "staged switch at " + std::to_string(next_),
                              {}});
      writer_->add_trace(TeamColor::Yellow, t);
    }
  }
  void close() { writer_->close(); }

 private:
  std::unique_ptr<replay::MatchLogWriter> writer_;
  int next_ = 0;
};

// Waits until a reader of `path` sees `frame` (the writer commits on its own thread).
void wait_committed(const std::string& path, std::int64_t frame) {
  for (int i = 0; i < 400; ++i) {
    try {
      if (replay::MatchLogReader::open(path).last_frame() >= frame) return;
    } catch (const std::exception&) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  FAIL() << "frame " << frame << " never committed";
}

TEST(FollowedLog, ServesFramesCommittedAfterItLoadedTheLog) {
  test::TempDir dir("vsss-follow-test");
  const std::string path = dir.file("live.vsslog");
  StagedRecording rec(path);
  rec.record_to(99);
  wait_committed(path, 99);

  FollowOptions options;
  options.poll_ms = 10;
  options.segment_frames = 60;
  options.reload_after_frames = 150;
  FollowedLog log(path, kTickBudgetNs, options);
  EXPECT_EQ(log.snapshot()->last_frame, 99);
  ViewerServer server(log, ServerOptions{});
  // Stopped and joined however the test ends (a failed ASSERT returns early).
  struct Serving {
    FollowedLog& log;
    ViewerServer& server;
    std::thread thread;
    ~Serving() {
      log.stop();
      server.stop();
      thread.join();
    }
  } serving{log, server, std::thread([&] { server.run(); })};
  httplib::Client client("127.0.0.1", server.port());
  auto get = [&](const std::string& url) {
    for (int i = 0; i < 100; ++i) {
      if (auto res = client.Get(url.c_str())) {
        EXPECT_EQ(res->status, 200) << url << ": " << res->body;
        return json::parse(res->body);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << url << ": no answer";
    return json();
  };
  EXPECT_EQ(get("/api/match")["follow"], true);
  EXPECT_EQ(get("/api/match")["last_frame"], 99);

  // Frames after the load, then past the tail's length, when the whole log is loaded again.
  for (int last : {199, 399, 420}) {
    rec.record_to(last);
    const auto s = log.wait_for_frame_after(last - 1, 5000);
    ASSERT_EQ(s->last_frame, last);
    // The 100 frames after the loaded 100 are kept as a settled segment (60 frames or more),
    // maybe with a tail after it; the whole log is not read again before 150.
    if (last == 199) {
      ASSERT_FALSE(s->segments.empty());
      EXPECT_EQ(s->segments.front()->reader().first_frame(), 100);
      EXPECT_GE(s->segments.front()->reader().frame_count(), 60);
      EXPECT_EQ(&s->holding(199), s->tail ? s->tail.get() : s->segments.back().get());
      EXPECT_EQ(&s->holding(99), s->base.get());
    }
    const json m = get("/api/match");
    EXPECT_EQ(m["last_frame"], last);
    EXPECT_EQ(m["frames"], last + 1);
    for (int n : {last - 60, last}) {
      const json f = get("/api/frame?frame=" + std::to_string(n));
      EXPECT_EQ(f["inspection"]["frame"], n);
      EXPECT_DOUBLE_EQ(f["inspection"]["ball"]["position_m"][0].get<double>(), 0.001 * n);
      EXPECT_DOUBLE_EQ(f["inspection"]["teams"][0]["timing_ms"]["total"].get<double>(), n / 1000.0);
    }
    const json tl = get("/api/timeline");
    std::vector<std::int64_t> switches;
    for (const json& sw : tl["switches"]["yellow"]) switches.push_back(sw["frame"]);
    std::vector<std::int64_t> expected;
    for (int f = 50; f <= last; f += 50) expected.push_back(f);
    EXPECT_EQ(switches, expected) << "up to frame " << last;
    const auto ticks = get("/api/timing")["tick_us"]["yellow"].get<std::vector<std::int64_t>>();
    ASSERT_EQ(ticks.size(), static_cast<std::size_t>(last + 1));
    for (int f = 0; f <= last; ++f) EXPECT_EQ(ticks[static_cast<std::size_t>(f)], f) << f;
    EXPECT_TRUE(tl["gaps"].empty());
  }
  // The tail (from frame 100) grew to 150 frames: the whole log was loaded again, at least up to
  // frame 249, and serves as the base.
  for (int i = 0; i < 300 && log.snapshot()->base->reader().last_frame() < 249; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_GE(log.snapshot()->base->reader().last_frame(), 249);
  // The long poll: at once when a newer frame is there, after its timeout when none comes.
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(get("/api/wait?after=10")["last_frame"], 420);
  const json w = get("/api/wait?after=420&timeout_ms=200");
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(w["last_frame"], 420);
  EXPECT_GE(waited_s, 0.2);
  EXPECT_LT(waited_s, 2.0);
  rec.record_to(421);
  const json newest = get("/api/wait?after=420&timeout_ms=5000&frame=1");
  EXPECT_EQ(newest["last_frame"], 421);
  EXPECT_EQ(newest["newest"]["inspection"]["frame"], 421);
  EXPECT_FALSE(get("/api/wait?after=421&timeout_ms=0&frame=1").contains("newest"));
  // Polling stops before the recording closes, as `vsss live --view` does (a viewer in another
  // process may go on: MatchLogLive.AReaderStillFollowingWhenTheRecordingEndsIsNoError).
  log.stop();
  rec.close();
}

// A followed log's newest frames are read again at every poll: their LoadedLog takes the team
// configurations its base rebuilt (shared, not rebuilt: most of a poll's cost before) and
// inspects every frame as the whole log does.
TEST(LoadedLog, ATailSharesItsBasesTeamConfigurationsAndInspectsAlike) {
  const std::string path = "tests/data/logs/format_2_0_6_frames.vsslog";
  const auto base = LoadedLog::open(path);
  const LoadedLog tail(replay::MatchLogReader::open(path, replay::ReadWindow{3}), *base);
  EXPECT_EQ(tail.reader().first_frame(), 3);
  for (TeamColor c : {TeamColor::Yellow, TeamColor::Blue}) {
    ASSERT_NE(base->inspector().config(c), nullptr);
    EXPECT_EQ(tail.inspector().config(c), base->inspector().config(c));
  }
  for (std::int64_t f : {3, 4, 5})
    EXPECT_EQ(replay::inspection_json(tail.inspector().inspect(f), 0.0),
              replay::inspection_json(base->inspector().inspect(f), 0.0))
        << f;
  EXPECT_EQ(tail.summary().frames, 0);  // only the log loaded whole has a summary
}

TEST(FollowedLog, AFixedLogsLongPollAnswersAtOnce) {
  test::TempDir dir("vsss-follow-test");
  const std::string path = dir.file("done.vsslog");
  StagedRecording rec(path);
  rec.record_to(30);
  rec.close();
  FixedLog log(LoadedLog::open(path));
  const ViewerApi api(log);
  const auto t0 = std::chrono::steady_clock::now();
  const ApiResponse r = api.get("/api/wait", {{"after", "30"}});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(json::parse(r.body)["follow"], false);
  EXPECT_EQ(api.get("/api/wait", {{"after", "x"}}).status, 400);
  EXPECT_EQ(api.get("/api/wait", {{"after", "1"}, {"timeout_ms", "10001"}}).status, 400);
  EXPECT_EQ(api.get("/api/wait", {}).status, 400);
}

}  // namespace
}  // namespace vsss::view
