// Private to analysis/: accumulates PlayAnalysis from the frames, in frame order, and the
// logged events.
#pragma once
#include <array>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "analysis/analysis_options.h"
#include "analysis/interval_tracker.h"
#include "analysis/play_analysis.h"
#include "replay/match_log.h"
#include "replay/recorded_sides.h"

namespace vsss::analysis {

class PlayAnalysisBuilder {
 public:
  // `sides`: which goal each team defended at each frame (the teams change ends at half time).
  PlayAnalysisBuilder(const AnalysisOptions& options, const replay::MatchMetadata& meta,
                      replay::RecordedSides sides, std::vector<replay::MatchEvent> events,
                      double frame_period_s);
  void add(const Frame& frame);
  // final_score: (yellow, blue) as the log's end says it, nullopt when the log has none.
  PlayAnalysis finish(std::optional<std::pair<int, int>> final_score);

 private:
  struct Touch {
    int robot_id = -1;
    double time_s = 0.0;
  };
  struct Attempt {
    Shot shot;
    double last_s = 0.0;
  };
  struct RobotState {
    bool has_last = false;
    std::int64_t last_frame = 0;
    double last_s = 0.0;
    Vec2 last_m;
    RobotDistance distance;
    RobotTrajectory trajectory;
  };
  struct BallSample {
    std::int64_t frame = 0;
    double time_s = 0.0;
    Vec2 position_m;
  };

  void track_touches(const Frame& f);
  void resolve_goals(std::int64_t up_to_frame);
  void count_possession(const Frame& f);
  void detect_shots(const Frame& f);
  void track_robots(const Frame& f);
  void add_thirds(PlayAnalysis& out) const;
  std::optional<Vec2> ball_velocity(const Frame& f) const;

  AnalysisOptions options_;
  FieldGeometry field_;
  double period_s_;
  replay::RecordedSides sides_;
  std::vector<replay::MatchEvent> events_;  // in frame order
  std::vector<Goal> goals_;
  std::size_t next_goal_ = 0;  // index in goals_ of the first goal without a scorer resolved
  std::array<Touch, 2> last_touch_{};  // by team order
  std::array<bool, 2> touched_{};
  std::array<std::int64_t, kPossessionStates> possession_frames_{};
  IntervalTracker<Possession> possession_tracker_;
  std::vector<TrackedInterval<Possession>> possession_intervals_;
  double heat_cell_m_;
  // Frames with the ball seen in each third (x_negative, middle, x_positive), by whether the
  // frame's half was played at the first half's ends (0) or the other ones (1).
  std::array<std::array<std::int64_t, 3>, 2> third_frames_{};
  std::int64_t frames_ = 0, ball_frames_ = 0;
  std::vector<std::int64_t> heat_frames_;
  int heat_columns_ = 0, heat_rows_ = 0;
  double heat_x_min_ = 0.0, heat_y_min_ = 0.0;
  std::vector<BallSample> ball_history_;                 // the last few seen, consecutive frames
  std::array<std::optional<Attempt>, 2> open_attempts_;  // [0]: toward +x, [1]: toward -x
  std::vector<Attempt> attempts_;
  std::map<std::pair<int, int>, RobotState> robots_;  // (team order, robot id)
};

}  // namespace vsss::analysis
