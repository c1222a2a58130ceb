#include "reports/frame_renderer.h"

#include <fmt/core.h>

#include <stdexcept>

#include "replay/frame_inspection.h"
#include "replay/reexecution.h"
#include "reports/tree_at_frame_figure.h"

namespace vsss::reports {

Canvas render_log_frame(const replay::MatchLogReader& log, std::int64_t frame, const Clock& clock,
                        const FieldRenderSettings& settings) {
  // Before the re-execution, which would run the whole match first.
  if (!log.frame(frame))
    throw std::runtime_error(fmt::format("{} holds no frame {}", log.path(), frame));
  std::map<TeamColor, TickTrace> traces;
  // A warm start a few seconds before the frame, checked against the record (replay's fast
  // path for one frame), rather than the whole match up to it.
  for (TeamColor team : replay::strategy_teams(log.metadata()))
    if (auto r = replay::regenerate_at(log.path(), team, frame, clock))
      traces.emplace(team, std::move(r->trace));
  return render_log_frame(log, FieldSceneBuilder(log.metadata()), frame, traces, settings);
}

Canvas render_log_frame(const replay::MatchLogReader& log, const FieldSceneBuilder& builder,
                        std::int64_t frame, const std::map<TeamColor, TickTrace>& traces,
                        const FieldRenderSettings& settings) {
  const auto f = log.frame(frame);
  if (!f) throw std::runtime_error(fmt::format("{} holds no frame {}", log.path(), frame));
  const auto previous = log.frame(frame - 1);
  std::vector<std::pair<TeamColor, const TickTrace*>> ticks;
  for (const auto& [team, trace] : traces) ticks.emplace_back(team, &trace);
  const RefereeCommand referee = log.referee_at(frame);
  return render_field(builder.build(*f, previous ? &*previous : nullptr, ticks, referee.half,
                                    frame_caption(*f, referee)),
                      settings);
}

Canvas render_tree_at_frame(const replay::MatchLogReader& log, TeamColor team, int robot_id,
                            std::int64_t frame, GraphvizRenderer& graphviz) {
  const replay::FrameInspector inspector(log);
  replay::InspectionRequest request;
  request.teams = {team};
  request.robot = robot_id;
  const replay::FrameInspection inspection = inspector.inspect(frame, request);
  for (const replay::TeamInspection& t : inspection.teams) {
    if (t.color != team) continue;
    if (!t.has_trace)
      throw std::runtime_error(
          fmt::format("{} holds no {} trace at frame {}", log.path(), to_string(team), frame));
    for (const replay::RobotInspection& r : t.robots) {
      if (r.trace.robot_id != robot_id || !r.trace.present) continue;
      if (!r.tree)
        throw std::runtime_error(fmt::format("no tree for role {}", to_string(r.trace.role)));
      TreeFigureSettings settings;
      settings.title = fmt::format("{} robot {} ({}) at frame {}, t = {:.2f} s: root {}",
                                   to_string(team), robot_id, to_string(r.trace.role), frame,
                                   t.trace.time_s, to_string(r.trace.root_status));
      return tree_at_frame_figure(r, settings, graphviz).canvas;
    }
  }
  throw std::runtime_error(
      fmt::format("{} robot {} was not ticked at frame {}", to_string(team), robot_id, frame));
}

void write_tree_at_frame(const replay::MatchLogReader& log, TeamColor team, int robot_id,
                         std::int64_t frame, GraphvizRenderer& graphviz,
                         const std::string& png_path) {
  render_tree_at_frame(log, team, robot_id, frame, graphviz).write_png(png_path);
}

}  // namespace vsss::reports
