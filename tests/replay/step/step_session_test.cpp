// `vsss replay step` on a staged log whose moments are known: a role switch at frame 40, a goal
// at frame 55, a tick over the budget at frame 70. Commands come from a string stream, as from a
// pipe.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "core/team/team_config.h"
#include "replay/match_log_writer.h"
#include "replay/step_session.h"
#include "tests/support/observations.h"
#include "tests/support/temp_dir.h"

namespace vsss::replay {
namespace {

constexpr int kFrames = 100;

class StepSessionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("vsss-step-test");
    path_ = new std::string(dir_->file("staged.vsslog"));
    const TeamConfig config = load_team_config("config");
    MatchMetadata meta;
    meta.source = "simulate";
    meta.teams.push_back(
        {TeamColor::Yellow, "vsss (config)", TeamKind::strategy(), true, config.files});
    MatchLogWriter w(*path_, meta);
    for (int f = 0; f < kFrames; ++f) {
      Frame frame;
      frame.number = f;
      frame.time_s = f / 60.0;
      frame.ball.seen = true;
      frame.ball.position_m = {0.01 * f, 0.0};
      frame.yellow.push_back(test::seen_robot(0, {-0.5, 0.0}, 0.0));
      w.add_frame(frame);
      if (f == 0) w.add_referee(0, RefereeCommand{Foul::GameOn});
      TickTrace t;
      t.frame_number = f;
      t.time_s = frame.time_s;
      t.total_ns = f == 70 ? 12'000'000 : 50'000;
      RobotTrace r;
      r.robot_id = 0;
      r.role = f >= 40 ? Role::Goalkeeper : Role::Main;
      r.root_status = bt::Status::Running;
      // The goalkeeper's root and its first child, as ticked.
      if (r.role == Role::Goalkeeper)
        r.nodes = {{0, bt::Status::Running, 900}, {1, bt::Status::Success, 300}};
      r.command = {1.5, 2.5};
      t.robots.push_back(r);
      if (f == 40) t.switches.push_back({0, Role::Main, Role::Goalkeeper, "staged switch", {}});
      w.add_trace(TeamColor::Yellow, t);
    }
    w.add_event({55, 55 / 60.0, "goal", TeamColor::Yellow, -1, "1-0", ""});
    w.close();
    log_ = new MatchLogReader(MatchLogReader::open(*path_));
  }
  static void TearDownTestSuite() {
    delete log_;
    delete path_;
    delete dir_;
  }

  // Runs `script` and returns the frames the session visited after each command.
  static std::vector<std::int64_t> frames_after(const std::vector<std::string>& script,
                                                std::string* output = nullptr) {
    StepSession s(*log_);
    std::vector<std::int64_t> out;
    std::ostringstream text;
    for (const auto& line : script) {
      s.execute(line, text);
      out.push_back(s.frame());
    }
    if (output) *output = text.str();
    return out;
  }

  static test::TempDir* dir_;
  static std::string* path_;
  static MatchLogReader* log_;
};

test::TempDir* StepSessionTest::dir_ = nullptr;
std::string* StepSessionTest::path_ = nullptr;
MatchLogReader* StepSessionTest::log_ = nullptr;

TEST_F(StepSessionTest, MovesByFramesAndJumpsToTheKnownMoments) {
  EXPECT_EQ(frames_after({"n", "n 5", "p", "p 100", "g 42", "t 1.0", "n 1000"}),
            (std::vector<std::int64_t>{1, 6, 5, 0, 42, 60, kFrames - 1}));
  EXPECT_EQ(frames_after({"s", "s"}), (std::vector<std::int64_t>{40, 40}));  // only one switch
  EXPECT_EQ(frames_after({"e", "b", "b"}), (std::vector<std::int64_t>{55, 70, 70}));
  EXPECT_EQ(frames_after({"g 56", "e"}), (std::vector<std::int64_t>{56, 56}));  // none after
}

// Counts as large as an int64 holds go to the ends (UBSan found at + k overflowing).
TEST_F(StepSessionTest, TheLargestCountsGoToTheEnds) {
  EXPECT_EQ(frames_after({"g 50", "n 9223372036854775807", "p 9223372036854775807",
                          "n 9223372036854775806", "g -9223372036854775808"}),
            (std::vector<std::int64_t>{50, kFrames - 1, 0, kFrames - 1, kFrames - 1}));
}

TEST_F(StepSessionTest, ShowsTheSwitchTheEventAndTheBudget) {
  std::string text;
  frames_after({"s"}, &text);
  EXPECT_NE(text.find("frame 40"), std::string::npos) << text;
  EXPECT_NE(text.find("switch: robot 0 main -> goalkeeper: staged switch"), std::string::npos)
      << text;
  frames_after({"e"}, &text);
  EXPECT_NE(text.find("event: goal yellow 1-0"), std::string::npos) << text;
  frames_after({"b"}, &text);
  EXPECT_NE(text.find("tick 12.000 ms  OVER BUDGET"), std::string::npos) << text;
  EXPECT_NE(text.find("wheels    1.50    2.50 rad/s"), std::string::npos) << text;
}

TEST_F(StepSessionTest, DrawsARobotsTreeWithItsStatuses) {
  std::string text;
  frames_after({"g 45", "tree 0"}, &text);
  EXPECT_NE(text.find("yellow robot 0 (goalkeeper) at frame 45, root RUNNING"), std::string::npos)
      << text;
  EXPECT_NE(text.find("[0] Goalkeeper (Sequence)  -> RUNNING"), std::string::npos) << text;
  EXPECT_NE(text.find("-> not ticked"), std::string::npos) << text;
  frames_after({"tree 7"}, &text);
  EXPECT_NE(text.find("has no robot 7"), std::string::npos) << text;
  frames_after({"tree 4294967296"}, &text);  // not robot 0 (2^32 cut to an int)
  EXPECT_NE(text.find("tree needs a robot id"), std::string::npos) << text;
}

TEST_F(StepSessionTest, BadCommandsAreAnsweredAndCounted) {
  StepSession s(*log_);
  std::istringstream in("zz\ng\ng 100000\nn -3\nt soon\ntree x\ntree 0 green\nh\nq\nn\n");
  std::ostringstream out;
  EXPECT_EQ(s.run(in, out), 7);
  EXPECT_EQ(s.frame(), 0);  // the n after q never ran
  EXPECT_NE(out.str().find("unknown command 'zz'"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("next role switch"), std::string::npos);  // the help
}

TEST_F(StepSessionTest, AWordTooManyIsAnErrorNotDropped) {
  StepSession s(*log_);
  std::istringstream in("g 2 5\nn 1 2\ns now\ntree 0 yellow x\nq please\nn\n");
  std::ostringstream out;
  EXPECT_EQ(s.run(in, out), 5);
  // No command with a surplus word ran: the frame is the one n moved to from the start.
  EXPECT_EQ(s.frame(), 1);
  EXPECT_NE(out.str().find("g takes one value; '5' is one word too many"), std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("s takes no value; 'now'"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("tree takes at most two values; 'x'"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace vsss::replay
