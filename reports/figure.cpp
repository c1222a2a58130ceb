#include "reports/figure.h"

#include <fmt/core.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "analysis/match_analysis.h"
#include "replay/frame_inspection.h"
#include "replay/reexecution.h"
#include "reports/field_scene_builder.h"
#include "reports/role_timeline_figure.h"

namespace vsss::reports {

namespace {

double points_of_cm(double cm) {
  return cm / kCmPerInch * kPointsPerInch;
}

CanvasOptions print_canvas(const FigureStyle& style) {
  CanvasOptions o;
  o.points_per_unit = 1.0;
  o.font_family = style.font;
  return o;
}

// The capital height of text at the style's font size.
double cap_height_pt(const FigureStyle& style) {
  return Canvas(1.0, 1.0, {255, 255, 255}, print_canvas(style)).cap_height(style.font_size_pt);
}

// Lines a tenth of the font size wide (0.8 pt at 8 pt): the field's thin lines stay visible in
// print, its thick ones (three times that) do not swamp a small field.
double stroke_pt(const FigureStyle& style) {
  return style.font_size_pt / 20.0;
}

Figure field_figure(const replay::MatchLogReader& log, const FigureRequest& r, const Clock& clock) {
  const auto frame = log.frame(r.frame);
  if (!frame) throw std::runtime_error(fmt::format("{} holds no frame {}", log.path(), r.frame));
  const FieldRenderSettings s = field_figure_settings(r);
  const auto teams = replay::strategy_teams(log.metadata());
  std::map<TeamColor, TickTrace> traces;
  for (TeamColor team : teams) {
    if (r.team && *r.team != team) continue;
    if (r.show.rrt) {
      // The trees are not in the log: a re-execution from a checked warm start regrows them.
      if (auto g = replay::regenerate_at(log.path(), team, r.frame, clock))
        traces.emplace(team, std::move(g->trace));
    } else if (auto t = log.trace(team, r.frame)) {
      traces.emplace(team, std::move(*t));
    }
  }
  const auto previous = log.frame(r.frame - 1);
  std::vector<std::pair<TeamColor, const TickTrace*>> ticks;
  for (const auto& [team, trace] : traces) ticks.emplace_back(team, &trace);
  const RefereeCommand referee = log.referee_at(r.frame);
  FieldScene scene = FieldSceneBuilder(log.metadata())
                         .build(*frame, previous ? &*previous : nullptr, ticks, referee.half,
                                frame_caption(*frame, referee));
  if (r.show.trails) {
    const double to_s = r.to_s.value_or(frame->time_s);
    const double from_s = r.from_s.value_or(std::max(0.0, to_s - 5.0));
    if (!(from_s < to_s))
      throw std::invalid_argument(
          fmt::format("--from ({:.2f} s) must be before --to ({:.2f} s)", from_s, to_s));
    scene.trails = trails_of(log, frame_at_time(log, from_s), frame_at_time(log, to_s));
    scene.trail_from_s = from_s;
    scene.trail_to_s = to_s;
  }
  return {render_field(scene, s), ""};
}

Figure tree_figure(const replay::MatchLogReader& log, const FigureRequest& r,
                   GraphvizRenderer& graphviz) {
  if (!r.robot) throw std::invalid_argument("--tree needs the robot's id");
  const auto teams = replay::strategy_teams(log.metadata());
  if (teams.empty()) throw std::runtime_error(log.path() + " has no strategy team");
  const TeamColor team = r.team.value_or(teams.front());
  const replay::FrameInspector inspector(log);
  replay::InspectionRequest request;
  request.teams = {team};
  request.robot = *r.robot;
  const replay::FrameInspection inspection = inspector.inspect(r.frame, request);
  const replay::RobotInspection* robot = nullptr;
  for (const replay::TeamInspection& t : inspection.teams)
    if (t.color == team && t.has_trace)
      for (const replay::RobotInspection& ri : t.robots)
        if (ri.trace.robot_id == *r.robot && ri.trace.present) robot = &ri;
  if (!robot)
    throw std::runtime_error(fmt::format("{} robot {} was not ticked at frame {} of {}",
                                         to_string(team), *r.robot, r.frame, log.path()));
  TreeFigureSettings s;
  s.canvas = print_canvas(r.style);
  s.text_px = cap_height_pt(r.style);
  s.stroke_px = stroke_pt(r.style);
  s.width_px = points_of_cm(r.style.width_cm);
  s.height_px = r.style.height_cm ? points_of_cm(*r.style.height_cm) : 0.0;
  s.layout = r.layout;
  s.colours = FigurePalette::of(r.style.palette);
  s.legend = r.style.legend;
  TreeFigure f = tree_at_frame_figure(*robot, s, graphviz);
  std::string note;
  if (f.scale < 0.999)
    note = fmt::format(
        "the tree was shrunk to {:.0f} % to fit {:.1f} cm: its text is {:.1f} pt (for {:g} pt, "
        "give --width-cm {:.1f}, or try the other --layout)",
        100.0 * f.scale, r.style.width_cm, r.style.font_size_pt * f.scale, r.style.font_size_pt,
        std::ceil(10.0 * r.style.width_cm / f.scale) / 10.0);
  return {std::move(f.canvas), note};
}

Figure timeline_figure(const replay::MatchLogReader& log, const FigureRequest& r) {
  const analysis::MatchAnalysis match = analysis::analyse(log, {});
  RoleTimelineSettings s;
  // The chart is laid out in its own units, ten of which make a tick label's capital: one unit
  // is then a tenth of the font's capital height in points, so the labels print at the size
  // asked.
  const double pt_per_unit = cap_height_pt(r.style) / 10.0;
  s.canvas = print_canvas(r.style);
  s.canvas.points_per_unit = pt_per_unit;
  s.width_px = points_of_cm(r.style.width_cm) / pt_per_unit;
  if (r.style.height_cm) s.height_px = points_of_cm(*r.style.height_cm) / pt_per_unit;
  s.team = r.team;
  s.from_s = r.from_s;
  s.to_s = r.to_s;
  s.title = false;
  s.legend = r.style.legend;
  s.colours = FigurePalette::of(r.style.palette);
  return {role_timeline_figure(match, s), ""};
}

}  // namespace

FieldRenderSettings field_figure_settings(const FigureRequest& r) {
  FieldRenderSettings s;
  s.width_px = points_of_cm(r.style.width_cm);
  s.height_px = r.style.height_cm ? points_of_cm(*r.style.height_cm) : 0.0;
  s.legend = r.style.legend;
  s.caption = false;  // a paper's caption says it
  s.canvas = print_canvas(r.style);
  s.stroke_px = stroke_pt(r.style);
  s.text_px = cap_height_pt(r.style);
  s.colours = FigurePalette::of(r.style.palette);
  s.show = r.show;
  s.team = r.team;
  s.robot = r.robot;
  s.crop = r.crop;
  s.trail = r.trail;
  return s;
}

std::int64_t frame_at_time(const replay::MatchLogReader& log, double time_s) {
  const std::int64_t first = log.first_frame(), last = log.last_frame();
  if (last < first) throw std::runtime_error(log.path() + " holds no complete frame");
  const auto time_of = [&](std::int64_t n) {
    const auto f = log.frame(n);
    return f ? f->time_s : -1.0;
  };
  if (time_s > time_of(last) + 1e-9)
    throw std::runtime_error(
        fmt::format("{} ends at {:.2f} s, before {:.2f} s", log.path(), time_of(last), time_s));
  // Frame times only grow: a binary search over the frame numbers.
  std::int64_t lo = first, hi = last;
  while (lo < hi) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    if (time_of(mid) + 1e-9 < time_s)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

Figure draw_figure(const replay::MatchLogReader& log, const FigureRequest& request,
                   const Clock& clock, GraphvizRenderer& graphviz) {
  if (!(request.style.width_cm > 0.0) || !(request.style.font_size_pt > 0.0) ||
      (request.style.height_cm && !(*request.style.height_cm > 0.0)))
    throw std::invalid_argument("--width-cm, --height-cm and --font-size-pt must be positive");
  switch (request.kind) {
    case FigureRequest::Kind::Field: return field_figure(log, request, clock);
    case FigureRequest::Kind::Tree: return tree_figure(log, request, graphviz);
    case FigureRequest::Kind::Timeline: return timeline_figure(log, request);
  }
  throw std::logic_error("unknown figure kind");
}

}  // namespace vsss::reports
