// `vsss replay step`: moving through a recorded match a command at a time, from a terminal or a
// script. The session reads one command per line and answers with the frame it lands on: the
// referee command, each team's roles and switches (with the coach's reasons), what each robot
// ran and the wheel speeds, and the tick's time against the budget. docs/replay.md lists the
// commands. Everything shown comes from the recorded traces: no re-execution is needed.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/clock/match_timing.h"
#include "replay/frame_inspection.h"
#include "replay/match_log_reader.h"

namespace vsss::replay {

class StepSession {
 public:
  // `budget_ns`: the tick budget that `b` looks for ticks over.
  explicit StepSession(const MatchLogReader& log, std::int64_t budget_ns = kTickBudgetNs);

  // Runs commands from `in` until `q` or the end of the input; `prompt` is written before each
  // command (empty from a pipe). Returns the number of commands that were not understood.
  int run(std::istream& in, std::ostream& out, const std::string& prompt = "");

  // One command; false after `q`. Unknown commands and bad arguments are answered with an
  // error line and the help hint, never an exception.
  bool execute(const std::string& line, std::ostream& out);

  std::int64_t frame() const { return frame_; }
  int errors() const { return errors_; }

 private:
  void show(std::ostream& out) const;
  void show_tree(std::ostream& out, TeamColor team, int robot) const;
  void move_to(std::int64_t frame, std::ostream& out);
  // The first frame after the current one in `frames` (sorted), or a message that there is none.
  void next_in(const std::vector<std::int64_t>& frames, const char* what, std::ostream& out);

  FrameInspection inspect() const;

  const MatchLogReader& log_;
  FrameInspector inspector_;
  std::int64_t budget_ns_;
  std::vector<TeamColor> teams_;        // with traces, yellow first
  std::vector<std::int64_t> frames_;    // every readable frame, ascending
  std::vector<std::int64_t> switches_;  // frames with a role switch in some team
  std::vector<std::int64_t> events_;    // frames of goals and fouls
  std::vector<std::int64_t> over_;      // frames with a tick over the budget
  std::int64_t frame_ = -1;
  int errors_ = 0;
};

}  // namespace vsss::replay
