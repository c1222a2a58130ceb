// `vsss live` end to end against FIRASim's protocol over loopback: a feeder sends recorded
// frames as Environment packets by multicast (out of and joined on 127.0.0.1, TTL 1), a
// receiver takes the Packet commands back, and both are checked against re-executing the log.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "core/team/team_config.h"
#include "tests/live/loop/live_test_support.h"

namespace vsss::live {
namespace {

using namespace std::chrono_literals;
using test::receive;

struct Session {
  std::vector<std::vector<RobotWheels>> batches;  // the command answering each frame
  bool every_batch_for_our_team = true;
  bool zero_after_silence = false;
  bool zero_after_kickoff = false;
  bool zero_after_sigint = false;
  std::optional<PlacementPacket> placement;
  std::optional<int> exit_status;
  nlohmann::json summary;
  std::string log;
  int garbage_sent = 0;  // on both sockets
  int referee_garbage_sent = 0;
  int stale_sent = 0;
  int dropped_sent = 0;  // absurd detections inside frames otherwise used
};

constexpr std::size_t kHaltedFrames = 10;

RefereeCommand command(Foul foul, TeamColor team = TeamColor::None) {
  RefereeCommand c;
  c.foul = foul;
  c.team = team;
  c.half = Half::First;
  c.timestamp_s = 1.0;
  return c;
}

// One live match: ready, STOP then GAME_ON, every frame in lock step (the next is sent once the
// command for the last came back, so none is skipped), silence, a KICKOFF, SIGINT.
Session play(const std::vector<Frame>& frames, TeamColor team, bool with_garbage,
             const test::TempDir& dir, const std::string& name) {
  Session s;
  const auto vision = test::endpoint("224.0.0.1", test::free_udp_port());
  const auto referee = test::endpoint("224.5.23.2", test::free_udp_port());
  const auto placement = test::endpoint("224.5.23.2", test::free_udp_port());
  const auto commands = test::endpoint("127.0.0.1", test::free_udp_port());
  UdpSocket command_in = UdpSocket::receiver(commands, test::loopback());
  UdpSocket placement_in = UdpSocket::receiver(placement, test::loopback());
  UdpSocket out = UdpSocket::sender(test::loopback());
  s.log = dir / (name + ".vsslog");
  test::VsssProcess vsss({"live", "--team", to_string(team), "--vision", vision.to_string(),
                          "--referee", referee.to_string(), "--placement", placement.to_string(),
                          "--interface", "127.0.0.1", "--output", "firasim:" + commands.to_string(),
                          "--record", s.log, "--duration", "120", "--json", "--no-status"},
                         dir / (name + ".json"));
  EXPECT_TRUE(vsss.started());
  auto next_batch = [&](std::chrono::milliseconds timeout) -> std::optional<CommandPacket> {
    auto bytes = receive(command_in, timeout);
    if (!bytes) return std::nullopt;
    auto d = decode_command_packet(*bytes);
    EXPECT_TRUE(d.value) << d.detail;
    if (d.value && d.value->team != team) s.every_batch_for_our_team = false;
    return d.value;
  };
  auto send = [&](const Endpoint& to, const std::string& bytes) {
    EXPECT_TRUE(out.send_to(to, bytes.data(), bytes.size()));
  };
  // Ready: with no vision yet, it stops every robot within 100 ms of starting.
  auto ready = next_batch(20000ms);
  EXPECT_TRUE(ready && test::all_zero(ready->robots)) << "no safety stop at start";
  send(referee, encode_referee_command(command(Foul::Stop)));
  auto stop_ack = next_batch(2000ms);  // STOP stops everyone at once: the referee is heard
  EXPECT_TRUE(stop_ack && test::all_zero(stop_ack->robots));
  send(referee, encode_referee_command(command(Foul::GameOn)));

  std::mt19937 rng(11);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::uint32_t step = static_cast<std::uint32_t>(16 * (i + 1));
    if (with_garbage) {
      std::string junk(1 + rng() % 120, '\0');
      for (char& c : junk) c = static_cast<char>(rng());
      const std::string valid = test::environment_bytes(frames[i], step);
      // A field of NaN width: absurd as a whole, refused.
      VisionPacket bad_field;
      bad_field.step_ms = step + 8;
      bad_field.frame = frames[i];
      bad_field.field = FiraField{std::nan(""), 1.5, 0.4, 0.1, 0.2, 0.7, 0.15, 0.375};
      switch (i % 8) {
        case 0: send(vision, junk); break;
        case 1: send(vision, valid.substr(0, valid.size() / 2)); break;
        case 2: send(vision, encode_command_packet({TeamColor::Blue, {{0, 9.0, 9.0}}})); break;
        case 3: send(vision, encode_environment(bad_field)); break;
        case 4: send(vision, valid.substr(0, valid.size() / 3)); break;  // and see below
        case 5: send(vision, encode_referee_command(command(Foul::GameOn))); break;
        case 6: send(vision, ""); break;
        case 7: break;
      }
      if (i % 8 != 7) ++s.garbage_sent;
      if (i % 25 == 0) {  // the referee's socket gets its share
        send(referee, junk);
        ++s.garbage_sent;
        ++s.referee_garbage_sent;
      }
    }
    if (i == frames.size() / 2) {
      // HALT mid-match: every robot stops at once, and stays stopped until GAME_ON.
      send(referee, encode_referee_command(command(Foul::Halt)));
      auto halt = next_batch(2000ms);
      EXPECT_TRUE(halt && test::all_zero(halt->robots)) << "no stop on HALT";
    }
    if (i == frames.size() / 2 + kHaltedFrames)
      send(referee, encode_referee_command(command(Foul::GameOn)));
    if (with_garbage && i % 8 == 4) {
      // The frame with one more robot, 12 m off the field or at NaN: that detection is dropped
      // and counted, the rest of the frame is the frame.
      Frame absurd = frames[i];
      RobotObservation ghost;
      ghost.id = 9;
      ghost.seen = true;
      ghost.pose.position_m = i % 16 == 4 ? Vec2{12.0, 0.0} : Vec2{std::nan(""), 0.1};
      absurd.blue.push_back(ghost);
      send(vision, test::environment_bytes(absurd, step));
      ++s.dropped_sent;
    } else {
      send(vision, test::environment_bytes(frames[i], step));
    }
    if (with_garbage && i % 8 == 7 && i > 0) {
      // A repeated older frame after the new one: stale, dropped, not garbage.
      send(vision, test::environment_bytes(frames[i - 1], step - 16));
      ++s.stale_sent;
    }
    auto batch = next_batch(3000ms);
    if (!batch) {
      ADD_FAILURE() << "no command for frame " << i;
      break;
    }
    s.batches.push_back(batch->robots);
  }
  // Vision silent: zero speeds within 100 ms (and repeated).
  auto silence = next_batch(1000ms);
  s.zero_after_silence = silence && test::all_zero(silence->robots);
  while (next_batch(0ms)) {
  }
  send(referee, encode_referee_command(command(Foul::Kickoff, team)));
  if (auto bytes = receive(placement_in, 2000ms)) s.placement = decode_placement(*bytes).value;
  auto kickoff = next_batch(1000ms);
  s.zero_after_kickoff = kickoff && test::all_zero(kickoff->robots);
  while (next_batch(0ms)) {
  }
  vsss.signal(SIGINT);
  std::optional<CommandPacket> last;
  while (auto b = next_batch(1000ms)) last = b;
  s.zero_after_sigint = last && test::all_zero(last->robots);
  s.exit_status = vsss.wait(20000ms);
  const std::string printed = vsss.output();
  try {
    s.summary = nlohmann::json::parse(printed);
  } catch (const std::exception&) {
    ADD_FAILURE() << "summary is not JSON: " << printed;
  }
  return s;
}

TEST(live_loopback, CommandsForEveryFrameEqualReexecutionOfTheLog) {
  auto frames = test::recorded_frames(300);
  // Partial frames, as a real camera sends them: the ball occluded now and then, a robot lost.
  for (std::size_t i = 13; i < frames.size(); i += 29) frames[i].ball.seen = false;
  for (std::size_t i = 7; i < frames.size(); i += 41) frames[i].blue.erase(frames[i].blue.begin());
  test::TempDir dir;
  const Session s = play(frames, TeamColor::Yellow, false, dir, "clean");
  ASSERT_EQ(s.exit_status, 0);
  ASSERT_EQ(s.batches.size(), frames.size());
  EXPECT_TRUE(s.every_batch_for_our_team);
  EXPECT_TRUE(s.zero_after_silence);
  EXPECT_TRUE(s.zero_after_kickoff);
  EXPECT_TRUE(s.zero_after_sigint);
  ASSERT_TRUE(s.placement) << "no placement for the KICKOFF";
  EXPECT_EQ(s.placement->team, TeamColor::Yellow);
  EXPECT_EQ(s.placement->robots.size(), 3u);
  EXPECT_EQ(s.summary["frames_ticked"], frames.size());
  EXPECT_EQ(s.summary["frames_skipped"], 0);
  EXPECT_EQ(s.summary["garbage_total"], 0);
  EXPECT_EQ(s.summary["stop_reason"], "SIGINT");

  // The horizons the world model predicted ahead by, as the summary counts them, are those of
  // the re-execution, frame for frame in total.
  std::map<int, std::int64_t> horizons;
  for (const auto& [k, v] : s.summary["horizon_frames"].items())
    horizons[std::stoi(k)] = v.get<std::int64_t>();
  std::int64_t counted = 0;
  for (const auto& [k, v] : horizons) counted += v;
  EXPECT_EQ(counted, static_cast<std::int64_t>(frames.size()));
  const test::Reexecuted reexecuted = test::reexecute(s.log, TeamColor::Yellow);
  EXPECT_EQ(horizons, reexecuted.horizons);

  const auto& expected = reexecuted.commands;
  ASSERT_EQ(expected.size(), frames.size());
  int moving = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(s.batches[i], expected[i]) << "frame " << i;
    ASSERT_EQ(s.batches[i].size(), 3u);
    for (int id = 0; id < 3; ++id) EXPECT_EQ(s.batches[i][id].id, id);
    if (!test::all_zero(s.batches[i])) ++moving;
  }
  // Under HALT every command is zero.
  for (std::size_t i = frames.size() / 2; i < frames.size() / 2 + kHaltedFrames; ++i)
    EXPECT_TRUE(test::all_zero(s.batches[i])) << "frame " << i << " under HALT";
  // The team played: GAME_ON was in force and the robots were driven.
  EXPECT_GT(moving, static_cast<int>(frames.size()) / 2);

  const auto log = replay::MatchLogReader::open(s.log);
  EXPECT_EQ(log.metadata().source, "live");
  EXPECT_EQ(log.frame_count(), static_cast<std::int64_t>(frames.size()));
  // The partial frames were played as they came.
  for (std::size_t i = 13; i < frames.size(); i += 29)
    EXPECT_FALSE(log.frame(static_cast<std::int64_t>(i))->ball.seen) << "frame " << i;
  const auto latency = log.latency(TeamColor::Yellow);
  ASSERT_EQ(latency.size(), frames.size());
  for (const auto& l : latency) {
    EXPECT_GT(l.arrival_to_command_ns, 0);
    EXPECT_LT(l.arrival_to_command_ns, 1'000'000'000);
    EXPECT_EQ(l.frames_skipped, 0);
  }
  bool placement_event = false, silence_event = false;
  for (const auto& e : log.events()) {
    placement_event |= e.kind == "placement";
    silence_event |= e.kind == "safety_stop" && e.detail.find("silent") != std::string::npos;
  }
  EXPECT_TRUE(placement_event);
  EXPECT_TRUE(silence_event);

  // `vsss replay verify` re-executes the live log like a simulated one.
  const auto [status, out] =
      test::run_command(std::string(VSSS_BINARY) + " replay verify " + s.log);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("ok: " + std::to_string(frames.size()) + " frames checked"), std::string::npos)
      << out;
}

TEST(live_loopback, GarbageInTheVisionStreamChangesNoDecision) {
  const auto frames = test::recorded_frames(240, 9);
  test::TempDir dir;
  const Session clean = play(frames, TeamColor::Blue, false, dir, "clean");
  const Session dirty = play(frames, TeamColor::Blue, true, dir, "dirty");
  ASSERT_EQ(clean.exit_status, 0);
  ASSERT_EQ(dirty.exit_status, 0);
  ASSERT_EQ(clean.batches.size(), frames.size());
  ASSERT_EQ(dirty.batches.size(), frames.size());
  // The core received exactly the frames of the clean run: no garbage reached it.
  const auto clean_log = replay::MatchLogReader::open(clean.log);
  const auto dirty_log = replay::MatchLogReader::open(dirty.log);
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(frames.size()); ++i) {
    const auto a = clean_log.frame(i), b = dirty_log.frame(i);
    ASSERT_TRUE(a && b) << "frame " << i;
    ASSERT_EQ(*b, *a) << "frame " << i;
  }
  // Every command the dirty run sent is what the core decides on those frames.
  const auto expected = test::reexecute(dirty.log, TeamColor::Blue).commands;
  ASSERT_EQ(expected.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i)
    ASSERT_EQ(dirty.batches[i], expected[i]) << "frame " << i;
  // And the same as the clean run's. The referee's commands come on another socket than the
  // frames, and two sockets keep no order between them: on a loaded machine a command can take
  // effect a frame later in one run than in the other (the logs say at which frame). Those
  // frames aside, every decision is the same; there may be one such frame per command. The
  // world model's filters restart at each new referee command (core/world/kalman_track.h), and
  // its latency compensation replays the commands sent: after such a frame its estimate may
  // differ in the last bits until it has forgotten that frame, memory_frames() later
  // (docs/world-model.md), and so may the decisions.
  const int horizon = load_team_config("config").world.memory_frames();
  int referee_timing = 0;
  std::int64_t differs_until = -1;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto f = static_cast<std::int64_t>(i);
    if (!same_command(clean_log.referee_at(f), dirty_log.referee_at(f))) {
      ++referee_timing;
      differs_until = f + horizon;
      continue;
    }
    if (f <= differs_until) continue;
    ASSERT_EQ(dirty.batches[i], clean.batches[i]) << "frame " << i;
  }
  EXPECT_LE(referee_timing, 4);
  EXPECT_TRUE(dirty.every_batch_for_our_team);
  EXPECT_EQ(dirty.summary["garbage_total"], dirty.garbage_sent) << dirty.summary.dump();
  EXPECT_EQ(dirty.summary["frames_stale"], dirty.stale_sent);
  EXPECT_EQ(dirty.summary["dropped_total"], dirty.dropped_sent) << dirty.summary.dump();
  for (const char* kind : {"robot.far_outside", "robot.not_finite"})
    EXPECT_GT(dirty.summary["dropped"].value(kind, 0), 0) << kind << ": " << dirty.summary.dump();
  EXPECT_EQ(dirty.summary["frames_ticked"], frames.size());
  for (const char* kind : {"vision.not_protobuf", "vision.wrong_message", "vision.absurd_value",
                           "referee.not_protobuf"})
    EXPECT_GT(dirty.summary["garbage"].value(kind, 0), 0) << kind << ": " << dirty.summary.dump();
  // The log reports the garbage, and still verifies.
  const auto log = replay::MatchLogReader::open(dirty.log);
  EXPECT_EQ(log.final_value("garbage_total"), std::to_string(dirty.garbage_sent));
  int garbage_events = 0;
  for (const auto& e : log.events()) garbage_events += e.kind == "garbage";
  // Events for the first 200 of each socket, then one saying the rest are only counted.
  const int vision_garbage = dirty.garbage_sent - dirty.referee_garbage_sent;
  ASSERT_GT(vision_garbage, 200);
  EXPECT_EQ(garbage_events, 200 + 1 + dirty.referee_garbage_sent);
  const auto [status, out] =
      test::run_command(std::string(VSSS_BINARY) + " replay verify " + dirty.log);
  EXPECT_EQ(status, 0) << out;
}

}  // namespace
}  // namespace vsss::live
