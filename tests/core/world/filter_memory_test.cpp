// The filters' memory is bounded (core/world/kalman_track.h): a world model started fresh at
// any frame gives, from world.memory_frames() frames on, bit for bit the state of one that saw
// the whole match; one started at a new referee command, from that frame on. Replay's warm
// start (replay/reexecution.h) relies on it.
#include <gtest/gtest.h>

#include <vector>

#include "core/world/synthetic_frames.h"
#include "core/world/world_model.h"

namespace vsss {
namespace {

RefereeCommand command(Foul foul) {
  RefereeCommand r;
  r.foul = foul;
  return r;
}

bool same_state(const WorldState& a, const WorldState& b) {
  auto same_robots = [](const std::vector<RobotState>& x, const std::vector<RobotState>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].id != y[i].id || x[i].present != y[i].present || x[i].pose != y[i].pose ||
          x[i].velocity_mps != y[i].velocity_mps ||
          x[i].angular_velocity_radps != y[i].angular_velocity_radps ||
          x[i].frames_unseen != y[i].frames_unseen)
        return false;
    return true;
  };
  return a.ball.present == b.ball.present && a.ball.position_m == b.ball.position_m &&
         a.ball.velocity_mps == b.ball.velocity_mps &&
         a.ball.frames_unseen == b.ball.frames_unseen && same_robots(a.allies, b.allies) &&
         same_robots(a.opponents, b.opponents);
}

// Camera-like frames: positions only, a few lost detections.
std::vector<Frame> frames(int count) {
  SyntheticFrames source(21);
  std::vector<Frame> out;
  for (int i = 0; i < count; ++i) {
    Frame f = source.next();
    for (auto* team : {&f.yellow, &f.blue})
      for (RobotObservation& r : *team) r.has_velocity = false;
    out.push_back(f);
  }
  return out;
}

// Commands that depend on nothing but the frame number, sent to robots 0 to 2.
void send(WorldModel& w, std::int64_t n) {
  std::vector<SentCommand> sent;
  for (int id = 0; id < 3; ++id)
    sent.push_back({id, {static_cast<double>((n * 7 + id * 3) % 41) - 20.0, 15.0}});
  w.commands_sent(n, sent);
}

TEST(FilterMemory, AFreshStartAgreesBitForBitAfterMemoryFrames) {
  for (const int latency : {0, 3}) {
    SCOPED_TRACE("vision_latency_frames " + std::to_string(latency));
    WorldModelSettings s;
    s.vision_latency_frames = latency;
    s.command_delay_frames = latency > 0 ? 2 : 0;
    const std::vector<Frame> input = frames(900);
    for (const int start : {137, 400, 611}) {
      SCOPED_TRACE("fresh from frame " + std::to_string(start));
      WorldModel whole_run({}, TeamColor::Yellow, false, s), fresh({}, TeamColor::Yellow, false, s);
      int differed = 0;
      for (int n = 0; n < 900; ++n) {
        whole_run.update(input[n], command(Foul::GameOn));
        send(whole_run, n);
        // The fresh model knows no command sent before it started, as a warm start.
        if (n < start) continue;
        fresh.update(input[n], command(Foul::GameOn));
        send(fresh, n);
        const bool same = same_state(whole_run.state(), fresh.state());
        if (n >= start + s.memory_frames())
          ASSERT_TRUE(same) << "frame " << n;
        else
          differed += !same;
      }
      // It did start out different: the test sees the memory it bounds.
      EXPECT_GT(differed, 10);
    }
  }
}

TEST(FilterMemory, ANewRefereeCommandIsAFreshStart) {
  const std::vector<Frame> input = frames(400);
  WorldModelSettings s;
  s.vision_latency_frames = 2;
  WorldModel whole({}, TeamColor::Yellow, false, s), fresh({}, TeamColor::Yellow, false, s);
  for (int n = 0; n < 400; ++n) {
    // GAME_ON, a STOP from frame 150, a FREE_BALL from 200, GAME_ON again from 260. During the
    // stoppage the team's commands are zero, which is what a fresh start assumes of the frames
    // it has not seen.
    const Foul foul =
        n < 150 ? Foul::GameOn : (n < 200 ? Foul::Stop : (n < 260 ? Foul::FreeBall : Foul::GameOn));
    whole.update(input[n], command(foul));
    if (foul == Foul::GameOn) send(whole, n);
    if (n < 260) continue;
    fresh.update(input[n], command(foul));
    if (foul == Foul::GameOn) send(fresh, n);
    ASSERT_TRUE(same_state(whole.state(), fresh.state())) << "frame " << n;
  }
}

}  // namespace
}  // namespace vsss
