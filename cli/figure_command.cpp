// `vsss figure`: one figure of a match log for a paper, as PDF, SVG or PNG (docs/figures.md).
#include <fmt/core.h>

#include <chrono>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cli/commands.h"
#include "cli/option_values.h"
#include "platform/staged_output_file.h"
#include "reports/cairo_renderer.h"
#include "reports/figure.h"

namespace vsss::cli {

namespace {

struct FigureOptions {
  std::string log;
  std::optional<std::int64_t> frame;
  std::optional<double> time_s, from_s, to_s;
  std::string out;
  bool force = false;
  bool field = false;
  std::optional<int> tree_robot;
  bool timeline = false;
  std::string show = "robots,ball,prediction,targets,paths,rrt,triangulation,labels";
  std::string team;
  std::optional<int> robot;
  std::string crop;
  std::string trails;  // "", "colour" or "dots"
  std::string layout = "vertical";
  double width_cm = 8.5;
  std::optional<double> height_cm;
  double font_size_pt = 8.0;
  std::string font = "DejaVu Sans";
  std::string palette = "default";
  bool no_legend = false;
  double dpi = 300.0;
};

reports::FieldRegion parse_crop(const std::string& text) {
  std::stringstream in(text);
  double v[4];
  char comma = 0;
  in >> v[0];
  for (int i = 1; i < 4; ++i) in >> comma >> v[i];
  if (!in || comma != ',' || !(in >> std::ws).eof() || !(v[0] < v[2]) || !(v[1] < v[3]))
    throw std::invalid_argument("--crop: '" + text +
                                "' is not x0,y0,x1,y1 in metres with x0 < x1 and y0 < y1");
  return {{v[0], v[1]}, {v[2], v[3]}};
}

int run_figure(const FigureOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const reports::ImageFormat format = reports::image_format_of(o.out);
  if ((o.field ? 1 : 0) + (o.tree_robot ? 1 : 0) + (o.timeline ? 1 : 0) > 1)
    throw std::invalid_argument("give one of --field, --tree and --timeline");
  reports::FigureRequest r;
  r.kind = o.tree_robot ? reports::FigureRequest::Kind::Tree
           : o.timeline ? reports::FigureRequest::Kind::Timeline
                        : reports::FigureRequest::Kind::Field;
  if (r.kind != reports::FigureRequest::Kind::Timeline && !o.frame && !o.time_s)
    throw std::invalid_argument("give the figure's --frame N or --time S");
  if (o.frame && o.time_s) throw std::invalid_argument("give --frame or --time, not both");
  r.from_s = o.from_s;
  r.to_s = o.to_s;
  if (r.from_s && r.to_s && !(*r.from_s < *r.to_s))
    throw std::invalid_argument("--from must be before --to");
  r.show = reports::parse_field_layers(o.show);
  if (!o.trails.empty()) {
    if (o.trails != "colour" && o.trails != "color" && o.trails != "dots")
      throw std::invalid_argument("--trails: '" + o.trails + "' is neither colour nor dots");
    r.show.trails = true;
    r.trail = o.trails == "dots" ? reports::FieldRenderSettings::Trail::Dots
                                 : reports::FieldRenderSettings::Trail::Colour;
  }
  if (!o.team.empty()) r.team = parse_team_color(o.team);
  r.robot = o.tree_robot ? o.tree_robot : o.robot;
  if (!o.crop.empty()) r.crop = parse_crop(o.crop);
  r.layout = reports::parse_tree_layout(o.layout);
  r.style.width_cm = o.width_cm;
  r.style.height_cm = o.height_cm;
  r.style.font_size_pt = o.font_size_pt;
  r.style.font = o.font;
  if (const std::string why = reports::unavailable_font_family(o.font); !why.empty())
    throw std::invalid_argument("--font: " + why);
  r.style.palette = reports::parse_palette_kind(o.palette);
  r.style.legend = !o.no_legend;

  StagedOutputFile out({"--out", o.out, o.force, {}}, StagedOutputFile::Unfinished::Remove);
  // A timeline, and a field with trails, read the whole log.
  replay::ReadWindow window;
  if (o.frame && r.kind != reports::FigureRequest::Kind::Timeline && !r.show.trails)
    window = reports::frame_drawing_window(*o.frame);
  const auto log = replay::MatchLogReader::open(o.log, window);
  if (o.frame) r.frame = *o.frame;
  if (o.time_s) r.frame = reports::frame_at_time(log, *o.time_s);
  const SteadyClock clock;
  reports::GraphvizRenderer graphviz;
  const reports::Figure figure = reports::draw_figure(log, r, clock, graphviz);
  figure.canvas.write(out.path(), format, o.dpi / reports::kPointsPerInch);
  out.publish();
  if (!figure.note.empty()) fmt::print(stderr, "vsss figure: {}\n", figure.note);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("figure {:.2f} x {:.2f} cm in {:.2f} s: {}\n",
             figure.canvas.width() * reports::kCmPerInch / reports::kPointsPerInch *
                 figure.canvas.display_list().points_per_unit,
             figure.canvas.height() * reports::kCmPerInch / reports::kPointsPerInch *
                 figure.canvas.display_list().points_per_unit,
             wall_s, o.out);
  return 0;
}

}  // namespace

void add_figure_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<FigureOptions>();
  CLI::App* c = app.add_subcommand(
      "figure",
      "A figure for a paper: the field, a robot's tree or a role timeline as PDF, SVG "
      "or PNG (docs/figures.md)");
  c->add_option("log", o->log, "Match log (.vsslog)")->required();
  c->add_option("--frame", o->frame, "The frame drawn")
      ->check(whole_number_in(0, std::numeric_limits<std::int64_t>::max()));
  c->add_option("--time", o->time_s, "Or the frame at this match time (s)")
      ->check(finite_in(0.0, kMaxTimeOptionS, "s"));
  c->add_option("--from", o->from_s, "Start of the trails' or the timeline's window (s)")
      ->check(finite_in(0.0, kMaxTimeOptionS, "s"));
  c->add_option("--to", o->to_s, "End of that window (s; trails: default the frame's time)")
      ->check(finite_in(0.0, kMaxTimeOptionS, "s"));
  c->add_option("--out", o->out, "FILE.pdf, FILE.svg or FILE.png")->required();
  add_force_flag(*c, o->force, "an existing --out file");
  c->add_flag("--field", o->field, "The field at the frame (the default)");
  c->add_option("--tree", o->tree_robot, "This robot's behaviour tree at the frame")
      ->check(whole_number_in(0, std::numeric_limits<int>::max()));
  c->add_flag("--timeline", o->timeline, "The role timeline over --from/--to");
  c->add_option("--show", o->show,
                "Field parts, comma-separated: robots,ball,prediction,targets,paths,rrt,"
                "triangulation,trails,labels (default all but trails)");
  c->add_option("--team", o->team,
                "yellow | blue: field: only its planning; tree: its robot (default the first "
                "strategy team); timeline: only its robots");
  c->add_option("--robot", o->robot, "Field: only this robot's planning")
      ->check(whole_number_in(0, std::numeric_limits<int>::max()));
  c->add_option("--crop", o->crop, "x0,y0,x1,y1: the part of the field drawn (m)");
  c->add_option("--trails", o->trails,
                "colour | dots: where the robots and the ball went over --from/--to, time by "
                "colour or by a dot every 0.5 s");
  c->add_option("--layout", o->layout, "vertical | horizontal: the tree's (default vertical)");
  c->add_option("--width-cm", o->width_cm, "Width (default 8.5, one column)")
      ->check(finite_in(0.5, 200.0, "cm"));
  c->add_option("--height-cm", o->height_cm, "Height (default: what the figure needs)")
      ->check(finite_in(0.5, 200.0, "cm"));
  c->add_option("--font-size-pt", o->font_size_pt, "Text size (default 8)")
      ->check(finite_in(2.0, 72.0, "pt"));
  c->add_option("--font", o->font,
                "Font family, installed (fontconfig name or sans-serif, serif, monospace; default "
                "DejaVu Sans)");
  c->add_option("--palette", o->palette, "default | greyscale | colourblind");
  c->add_flag("--no-legend", o->no_legend, "No legend");
  c->add_option("--dpi", o->dpi, "Resolution of a PNG (default 300)")
      ->check(finite_in(10.0, 2400.0, "dpi"));
  c->callback([o, &run] { run = [o] { return run_figure(*o); }; });
}

}  // namespace vsss::cli
