// Shared helpers of the referee tests: a physics world and a referee stepped together one camera
// frame at a time, as the match runner does (physics first, then the referee), and staging.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/physics_world.h"
#include "sim/referee.h"

namespace vsss::sim::test {

inline constexpr double kFrameS = 1.0 / 60.0;

struct Match {
  explicit Match(RefereeSettings settings = {}, FieldGeometry field = FieldGeometry::division_b())
      : world(field, PhysicsSettings{}), referee(field, settings) {
    world.set_kickoff_positions(settings.blue_on_left);
  }

  double time_s() const { return static_cast<double>(frame) * kFrameS; }

  // One frame: physics, then the referee.
  const RefereeCommand& tick() {
    world.step();
    ++frame;
    return referee.update(world, frame, time_s());
  }
  // Ticks until the command is GAME_ON; returns the frames it took (-1 if it never came).
  int to_game_on(int max_frames = 600) {
    for (int i = 1; i <= max_frames; ++i)
      if (tick().foul == Foul::GameOn) return i;
    return -1;
  }
  // Ticks until the command changes or `max_frames` pass; returns the frames ticked.
  int until_command_changes(int max_frames) {
    const RefereeCommand start = referee.command();
    for (int i = 1; i <= max_frames; ++i)
      if (!(tick() == start)) return i;
    return max_frames;
  }
  // Every robot parked by the side walls, out of both goal areas and of the way of the tests.
  void park_robots() {
    const double xs[] = {-0.40, 0.0, 0.40};
    for (int id = 0; id < 3; ++id) {
      world.place_robot(TeamColor::Blue, id, Pose{{xs[id], 0.55}, 0.0});
      world.place_robot(TeamColor::Yellow, id, Pose{{xs[id], -0.55}, 0.0});
    }
  }
  std::vector<RefereeEvent> events() { return referee.take_events(); }

  PhysicsWorld world;
  Referee referee;
  std::int64_t frame = 0;
};

}  // namespace vsss::sim::test
