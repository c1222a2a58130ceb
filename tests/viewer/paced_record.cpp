// Records a finished match log again, through the match log's own writer, at the pace of live
// play, for measuring `vsss view --follow` (tests/viewer/measure.mjs): the first frames at once,
// then one frame every 1/60 s with its traces and referee commands, as `vsss live --record`
// hands them over. Prints a line per frame handed over: the wall time in milliseconds since the
// epoch (the browser's clock) and the frame's number.
//
//   viewer_paced_record SRC DST [SECONDS [START_FRAMES]]
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "replay/match_log_reader.h"
#include "replay/match_log_writer.h"

int main(int argc, char** argv) {
  using namespace vsss;
  using namespace vsss::replay;
  if (argc < 3 || argc > 5) {
    std::cerr << "usage: viewer_paced_record SRC DST [SECONDS [START_FRAMES]]\n";
    return 2;
  }
  try {
    const double seconds = argc > 3 ? std::stod(argv[3]) : 20.0;
    const std::int64_t start_frames = argc > 4 ? std::stoll(argv[4]) : 600;
    const auto src = MatchLogReader::open(argv[1]);
    LogWriterOptions options;
    options.readable_while_recording = true;
    MatchLogWriter writer(argv[2], src.metadata(), options);
    const auto commands = src.referee_commands();
    std::size_t next_command = 0;
    const std::int64_t first = src.first_frame();
    const std::int64_t last =
        std::min(src.last_frame(), first + start_frames + static_cast<std::int64_t>(seconds * 60));
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t n = first; n <= last; ++n) {
      const auto f = src.frame(n);
      if (!f) continue;
      if (n >= first + start_frames)
        std::this_thread::sleep_until(
            start +
            std::chrono::duration<double>(static_cast<double>(n - first - start_frames) / 60.0));
      while (next_command < commands.size() && commands[next_command].first <= n) {
        writer.add_referee(commands[next_command].first, commands[next_command].second);
        ++next_command;
      }
      writer.add_frame(*f);
      for (TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
        if (auto t = src.trace(team, n)) writer.add_trace(team, std::move(*t));
      const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count();
      std::printf("%lld %lld\n", static_cast<long long>(ms), static_cast<long long>(n));
      std::fflush(stdout);
    }
    writer.close();
  } catch (const std::exception& e) {
    std::cerr << "viewer_paced_record: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
