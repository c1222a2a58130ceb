// Single frames of a match log on demand: the field at one frame with every strategy team's RRT
// trees and paths (`vsss replay render LOG --frame N`), and one robot's behaviour tree with each
// node's status at that frame (`--tree ROBOT`).
#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "core/clock/clock.h"
#include "replay/match_log_reader.h"
#include "reports/canvas.h"
#include "reports/field_renderer.h"
#include "reports/field_scene_builder.h"
#include "reports/graphviz_renderer.h"

namespace vsss::reports {

// The field at `frame`, each strategy team re-executed up to it (from a checked warm start, or
// from the first frame: replay::regenerate_at) so that its RRT trees can be drawn. Throws
// std::runtime_error when the log does not hold the frame.
Canvas render_log_frame(const replay::MatchLogReader& log, std::int64_t frame, const Clock& clock,
                        const FieldRenderSettings& settings = {});

// The same from traces regenerated beforehand (the report regenerates all its snapshots in one
// pass): `traces` holds the strategy teams' ticks of `frame`.
Canvas render_log_frame(const replay::MatchLogReader& log, const FieldSceneBuilder& builder,
                        std::int64_t frame, const std::map<TeamColor, TickTrace>& traces,
                        const FieldRenderSettings& settings = {});

// Robot `robot_id`'s tree of `team` at `frame` with each node's status (FrameInspection's: the
// recorded trace, nothing re-executed), titled, at screen size. Throws std::runtime_error when
// the log has no trace of that team at that frame or the robot was not ticked.
Canvas render_tree_at_frame(const replay::MatchLogReader& log, TeamColor team, int robot_id,
                            std::int64_t frame, GraphvizRenderer& graphviz);
// The same written as a PNG.
void write_tree_at_frame(const replay::MatchLogReader& log, TeamColor team, int robot_id,
                         std::int64_t frame, GraphvizRenderer& graphviz,
                         const std::string& png_path);

}  // namespace vsss::reports
