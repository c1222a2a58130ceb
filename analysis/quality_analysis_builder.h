// Accumulates QualityAnalysis from a match's frames, referee commands and traces. The one code
// path of the quality figures: analyse() feeds it from a match log, and `vsss simulate` from the
// match as it is played (QualityFeed below), so both give the same numbers for the same match.
// It keeps a few numbers per robot and frame (about 12 MB for a 600 s match) and computes
// everything in finish(), so the three kinds of input may come interleaved in any way.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "analysis/analysis_options.h"
#include "analysis/quality_analysis.h"
#include "core/geometry/field_geometry.h"
#include "core/referee/referee_command.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"

namespace vsss::analysis {

class QualityAnalysisBuilder {
 public:
  // frame_period_s: how long each frame counts (LogCoverage::frame_period_s for a log).
  QualityAnalysisBuilder(const AnalysisOptions& options, const FieldGeometry& field,
                         double frame_period_s);

  // Frames in increasing frame order (a frame not after the previous one is ignored).
  void add_frame(const Frame& frame);
  // The command in force from `frame` on (as MatchLogReader::referee_at reads it). Without any
  // command at all (a staged log, a session without a referee) every frame counts as play.
  void add_referee(std::int64_t frame, const RefereeCommand& command);
  // Each team's traces in frame order; a team with traces has commanded reversals and stuck.
  void add_trace(TeamColor team, const TickTrace& trace);

  QualityAnalysis finish() const;

 private:
  struct FrameRow {
    std::int64_t number = 0;
    double time_s = 0.0;
    bool ball_seen = false;
    Vec2 ball_m;
  };
  struct RobotRow {
    bool seen = false;
    Vec2 position_m;
    double heading_rad = 0.0;
  };
  struct CommandRow {
    std::int64_t frame = 0;
    bool present = false;              // the world model had the robot
    double forward_radps = 0.0;        // (left + right) / 2
    double fastest_wheel_radps = 0.0;  // max(|left|, |right|)
    Role role = Role::Assistant;
  };
  using RobotKey = std::pair<int, int>;  // (team order, robot id)
  // A few robots: found by a linear search, in the order they appeared.
  template <class Row>
  struct RowsOf {
    RobotKey key;
    std::vector<Row> rows;
  };
  template <class Row>
  static std::vector<Row>& rows_of(std::vector<RowsOf<Row>>& all, RobotKey key,
                                   std::size_t capacity);

  AnalysisOptions options_;
  FieldGeometry field_;
  double period_s_;
  std::vector<FrameRow> frames_;
  std::vector<RowsOf<RobotRow>> robots_;  // a row per frame (fewer: unseen in the last ones)
  std::vector<RowsOf<CommandRow>> commands_;
  std::array<bool, 2> traced_{};
  std::vector<std::pair<std::int64_t, vsss::Foul>> referee_;
};

// Feeds a builder from a match as it is played. Base is sim::MatchObserver (sim/match_runner.h),
// or an observer derived from it whose own calls still run after the builder's: it is a template
// parameter so that analysis does not depend on sim (docs/architecture.md, "Dependencies"), and
// `vsss simulate` and the tests use this one adapter.
template <class Base>
class QualityFeed : public Base {
 public:
  template <class... BaseArgs>
  explicit QualityFeed(QualityAnalysisBuilder& builder, BaseArgs&&... base)
      : Base(std::forward<BaseArgs>(base)...), builder_(builder) {}
  void on_frame(const Frame& f) override {
    builder_.add_frame(f);
    Base::on_frame(f);
  }
  void on_referee(std::int64_t frame, const RefereeCommand& c) override {
    builder_.add_referee(frame, c);
    Base::on_referee(frame, c);
  }
  void on_trace(TeamColor team, const TickTrace& t) override {
    builder_.add_trace(team, t);
    Base::on_trace(team, t);
  }

 private:
  QualityAnalysisBuilder& builder_;
};

}  // namespace vsss::analysis
