// Fills a field frame's scene (field_scene.h) from what a match log holds for one frame: the
// frame's robots and ball, the ball's predicted course, and for each strategy team its trace of
// that frame (recorded, or regenerated with the RRT trees) and the triangulation of its
// assistant's positioning samples, turned from the team's frame into field coordinates.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/referee/referee_command.h"
#include "core/referee/team_sides.h"
#include "core/trace/tick_trace.h"
#include "core/world/frame.h"
#include "replay/match_log.h"
#include "replay/match_log_reader.h"
#include "reports/field_scene.h"

namespace vsss::reports {

// How far ahead the ball's course is drawn: the longest prediction of the strategy's
// "Predictive RRT to Ball" (config/strategy.json, PredictiveRRTToBall.max_horizon_s).
inline constexpr double kBallPredictionHorizonS = 0.8;

class FieldSceneBuilder {
 public:
  // Rebuilds each strategy team's recorded configuration once (for its triangulation); throws
  // what replay::recorded_config throws.
  explicit FieldSceneBuilder(const replay::MatchMetadata& meta);

  // `previous`: the frame before, for the ball's velocity when the frame carries none (null: no
  // prediction). `traces`: the strategy teams' ticks of this frame. `half`: that of the referee
  // command in force at the frame, which says on which side each team played it.
  FieldScene build(const Frame& frame, const Frame* previous,
                   const std::vector<std::pair<TeamColor, const TickTrace*>>& traces, Half half,
                   std::string caption) const;

 private:
  FieldGeometry field_;
  // Per strategy team, to locate the ball in its triangulation and draw it: its sides, and the
  // positioning itself.
  struct Positioning;
  std::map<TeamColor, std::shared_ptr<const Positioning>> positioning_;
  // The team's triangulation drawn in field coordinates for `half`, the triangle holding the
  // ball marked.
  TriangulationMark triangulation(TeamColor team, const Positioning& p, Half half,
                                  const std::optional<Vec2>& ball_m) const;
};

// Where every robot seen and the ball went from frame `from` to frame `to` (inclusive), one
// trail each (robots of both teams, then the ball), for a field frame's trails.
std::vector<TrailMark> trails_of(const replay::MatchLogReader& log, std::int64_t from,
                                 std::int64_t to);

// "t = 84.70 s  frame 5082  GAME_ON": the caption of a frame.
std::string frame_caption(const Frame& frame, const RefereeCommand& referee);

}  // namespace vsss::reports
