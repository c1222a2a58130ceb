#include "sim/calibration_comparison.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/geometry/angle.h"

namespace vsss::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// FIRASim's casters rock the body for a while after it stops: below these it is at rest.
constexpr double kRestSpeedMps = 0.005, kRestTurnRadps = 0.05;
constexpr int kRollingAgainFrames = 8;  // 0.128 s at 16 ms: the README's "e after 0.128 s"

double forward_speed(const TrialFrame& f) {
  return f.robot_velocity_mps.dot(f.robot.forward());
}

bool is_zero(const std::optional<WheelCommand>& c) {
  return c && c->left_radps == 0.0 && c->right_radps == 0.0;
}

// Index of the frame after which (0, 0) was first sent following a non-zero command: the end of
// the drive. -1 when the trial never drives.
int drive_end(const TrialRun& run) {
  bool driven = false;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const TrialFrame& f = run.frames[i];
    if (f.k < 0 || !f.sent) continue;
    if (!is_zero(f.sent)) driven = true;
    if (driven && is_zero(f.sent)) return static_cast<int>(i);
  }
  return -1;
}

int index_of_k(const TrialRun& run, int k) {
  for (std::size_t i = 0; i < run.frames.size(); ++i)
    if (run.frames[i].k == k) return static_cast<int>(i);
  return -1;
}

// Least-squares slope of ys against xs.
double slope(const std::vector<double>& xs, const std::vector<double>& ys) {
  const std::size_t n = xs.size();
  if (n < 2) return kNaN;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += xs[i];
    my += ys[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) * (xs[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : kNaN;
}

// Time from frame `from` until `value` first reaches `target` (interpolated between frames).
template <typename Value>
double rise_time(const TrialRun& run, int from, int until, double target, Value value) {
  for (int i = from + 1; i <= until; ++i) {
    const double a = value(run.frames[i - 1]), b = value(run.frames[i]);
    if (b >= target) {
      const double dt = run.frames[i].t_s - run.frames[i - 1].t_s;
      const double frac = b > a ? (target - a) / (b - a) : 1.0;
      return run.frames[i - 1].t_s + std::clamp(frac, 0.0, 1.0) * dt - run.frames[from].t_s;
    }
  }
  return kNaN;
}

Figure report(std::string name, std::string unit, double value) {
  return {std::move(name), std::move(unit), value, Check::kReport, 0.0, 0.0};
}
Figure relative(std::string name, std::string unit, double value, double bound, double floor) {
  return {std::move(name), std::move(unit), value, Check::kRelative, bound, floor};
}
Figure absolute(std::string name, std::string unit, double value, double bound) {
  return {std::move(name), std::move(unit), value, Check::kAbsolute, bound, 0.0};
}

// A: a step of the wheel speeds held, then (0, 0). The acceptance bounds: steady speed and turn
// rate 5 %, 63 % rise times 20 %, braking distance (and turn) 20 %.
std::vector<Figure> step_response(const TrialRun& run) {
  std::vector<Figure> out;
  const int start = index_of_k(run, 0), stop = drive_end(run);
  if (start < 0 || stop < start + 16) return out;
  double v_sum = 0, w_sum = 0;
  for (int i = stop - 15; i <= stop; ++i) {
    v_sum += forward_speed(run.frames[i]);
    w_sum += run.frames[i].robot_turn_radps;
  }
  const double v_ss = v_sum / 16.0, w_ss = w_sum / 16.0;
  const bool moves = std::abs(v_ss) > 0.05, turns = std::abs(w_ss) > 0.5;
  const double sv = v_ss < 0 ? -1.0 : 1.0, sw = w_ss < 0 ? -1.0 : 1.0;
  const auto speed = [&](const TrialFrame& f) { return sv * forward_speed(f); };
  const auto turn = [&](const TrialFrame& f) { return sw * f.robot_turn_radps; };
  out.push_back(relative("speed", "m/s", v_ss, 0.05, 0.005));
  out.push_back(relative("turn", "rad/s", w_ss, 0.05, 0.05));
  {  // the ramp between 10 % and 90 % of the steady value
    std::vector<double> t, v, w;
    std::vector<double> tw;
    for (int i = start; i <= stop; ++i) {
      const TrialFrame& f = run.frames[i];
      if (speed(f) >= 0.1 * std::abs(v_ss) && speed(f) <= 0.9 * std::abs(v_ss)) {
        t.push_back(f.t_s);
        v.push_back(forward_speed(f));
      }
      if (turn(f) >= 0.1 * std::abs(w_ss) && turn(f) <= 0.9 * std::abs(w_ss)) {
        tw.push_back(f.t_s);
        w.push_back(f.robot_turn_radps);
      }
    }
    out.push_back(report("accel", "m/s^2", moves ? slope(t, v) : kNaN));
    out.push_back(report("turn accel", "rad/s^2", turns ? slope(tw, w) : kNaN));
  }
  out.push_back(relative("rise v", "s",
                         moves ? rise_time(run, start, stop, 0.632 * std::abs(v_ss), speed) : kNaN,
                         0.20, 0.0));
  out.push_back(relative("rise w", "s",
                         turns ? rise_time(run, start, stop, 0.632 * std::abs(w_ss), turn) : kNaN,
                         0.20, 0.0));
  double path = 0, turned = 0, rebound = 0;
  int at_rest_from = static_cast<int>(run.frames.size()) - 1;
  for (int i = stop; i + 1 < static_cast<int>(run.frames.size()); ++i) {
    const TrialFrame &a = run.frames[i], &b = run.frames[i + 1];
    path += distance(a.robot.position_m, b.robot.position_m);
    turned += angle_difference_rad(b.robot.heading_rad, a.robot.heading_rad);
    rebound = std::min(rebound, speed(b));
  }
  for (int i = static_cast<int>(run.frames.size()) - 1; i > stop; --i) {
    const TrialFrame& f = run.frames[i];
    if (std::abs(forward_speed(f)) >= kRestSpeedMps ||
        std::abs(f.robot_turn_radps) >= kRestTurnRadps)
      break;
    at_rest_from = i;
  }
  out.push_back(relative("brake dist", "m", moves ? path : kNaN, 0.20, 0.0));
  out.push_back(relative("brake turn", "rad", turns ? turned : kNaN, 0.20, 0.0));
  out.push_back(report("brake time", "s", run.frames[at_rest_from].t_s - run.frames[stop].t_s));
  out.push_back(report("rebound v", "m/s", moves ? sv * rebound : kNaN));
  return out;
}

// B: commands switched back and forth; where the robot got to.
std::vector<Figure> switching(const TrialRun& run) {
  std::vector<Figure> out;
  const int start = index_of_k(run, 0), stop = drive_end(run);
  if (start < 0 || stop < start) return out;
  const TrialFrame& first = run.frames[start];
  const Vec2 ahead = first.robot.forward();
  double turned = 0, lo = 0, hi = 0;
  for (int i = start; i < stop; ++i) {
    turned +=
        angle_difference_rad(run.frames[i + 1].robot.heading_rad, run.frames[i].robot.heading_rad);
    const double along = (run.frames[i + 1].robot.position_m - first.robot.position_m).dot(ahead);
    lo = std::min(lo, along);
    hi = std::max(hi, along);
  }
  double final_turn = turned;
  for (std::size_t i = static_cast<std::size_t>(stop); i + 1 < run.frames.size(); ++i)
    final_turn +=
        angle_difference_rad(run.frames[i + 1].robot.heading_rad, run.frames[i].robot.heading_rad);
  out.push_back(
      report("disp", "m", (run.frames[stop].robot.position_m - first.robot.position_m).dot(ahead)));
  out.push_back(report("disp min", "m", lo));
  out.push_back(report("disp max", "m", hi));
  out.push_back(report("turned", "rad", turned));
  out.push_back(report("mean w", "rad/s", turned / (run.frames[stop].t_s - first.t_s)));
  out.push_back(report("final disp", "m",
                       (run.frames.back().robot.position_m - first.robot.position_m).dot(ahead)));
  out.push_back(report("final turn", "rad", final_turn));
  return out;
}

// C: the ball rolling alone, maybe into a wall. Bounds: deceleration 10 %, restitution 0.1.
std::vector<Figure> ball_alone(const TrialRun& run) {
  std::vector<Figure> out;
  const int start = index_of_k(run, replay_start_k(run));
  if (start < 0) return out;
  const int n = static_cast<int>(run.frames.size());
  int bounce = -1, axis = 0;
  for (int i = start + 1; i < n && bounce < 0; ++i) {
    const Vec2 a = run.frames[i - 1].ball_velocity_mps, b = run.frames[i].ball_velocity_mps;
    if (a.x * b.x < 0 && std::abs(a.x) > 0.02) {
      bounce = i;
      axis = 0;
    } else if (a.y * b.y < 0 && std::abs(a.y) > 0.02) {
      bounce = i;
      axis = 1;
    }
  }
  std::vector<double> t, v;
  for (int i = start + 1; i < (bounce < 0 ? n : bounce); ++i) {
    const double speed = run.frames[i].ball_velocity_mps.norm();
    if (speed < 0.03) break;
    t.push_back(run.frames[i].t_s);
    v.push_back(speed);
  }
  const double decel = -slope(t, v);
  out.push_back(relative("decel", "m/s^2", decel, 0.10, 0.0));
  const auto normal = [axis](Vec2 v) { return axis == 0 ? v.x : v.y; };
  const auto along = [axis](Vec2 v) { return axis == 0 ? v.y : v.x; };
  double in = kNaN, e_first = kNaN, e_rolling = kNaN, keep = kNaN;
  if (bounce > 0) {
    const Vec2 before = run.frames[bounce - 1].ball_velocity_mps;
    in = std::abs(normal(before));
    e_first = -normal(run.frames[bounce].ball_velocity_mps) / normal(before);
    if (bounce + kRollingAgainFrames < n)
      e_rolling =
          -normal(run.frames[bounce + kRollingAgainFrames].ball_velocity_mps) / normal(before);
    if (std::abs(along(before)) > 0.05 && bounce + kRollingAgainFrames < n)
      keep = along(run.frames[bounce + kRollingAgainFrames].ball_velocity_mps) / along(before);
  }
  out.push_back(report("wall vn", "m/s", in));
  out.push_back(absolute("e first", "", e_first, 0.1));
  out.push_back(absolute("e 0.128s", "", e_rolling, 0.1));
  out.push_back(report("vt keep", "", keep));
  out.push_back(report("end speed", "m/s", run.frames.back().ball_velocity_mps.norm()));
  return out;
}

// D: the robot drives into (or spins against) a ball at rest. Bound: the ball's speed 15 %.
std::vector<Figure> robot_and_ball(const TrialRun& run) {
  std::vector<Figure> out;
  const int start = index_of_k(run, 0), stop = drive_end(run);
  const int n = static_cast<int>(run.frames.size());
  if (start < 0 || stop < start) return out;
  int contact = -1, peak = start;
  for (int i = start; i < n; ++i) {
    const double speed = run.frames[i].ball_velocity_mps.norm();
    if (contact < 0 && speed > 0.02) contact = i;
    if (speed > run.frames[peak].ball_velocity_mps.norm()) peak = i;
  }
  const bool pushes = contact >= 0 && std::abs(forward_speed(run.frames[contact])) > 0.1;
  double after_hit = kNaN;
  if (pushes && contact + 3 < n) {
    after_hit = 0;
    for (int i = contact; i < contact + 4; ++i)
      after_hit += run.frames[i].ball_velocity_mps.norm() / 4;
  }
  const int later = stop + 31;  // 0.5 s at 16 ms
  out.push_back(report("robot v hit", "m/s", pushes ? forward_speed(run.frames[contact]) : kNaN));
  out.push_back(relative("ball after hit", "m/s", after_hit, 0.15, 0.0));
  out.push_back(relative("ball end drive", "m/s",
                         pushes ? run.frames[stop].ball_velocity_mps.norm() : kNaN, 0.15, 0.0));
  out.push_back(relative("ball +0.5s", "m/s",
                         pushes && later < n ? run.frames[later].ball_velocity_mps.norm() : kNaN,
                         0.15, 0.0));
  out.push_back(relative("ball peak", "m/s", run.frames[peak].ball_velocity_mps.norm(), 0.15, 0.0));
  out.push_back(report("peak dir", "deg",
                       run.frames[peak].ball_velocity_mps.angle_rad() * 180.0 / 3.14159265358979));
  out.push_back(
      report("ball moved", "m", distance(run.frames.back().ball_m, run.frames[start].ball_m)));
  out.push_back(
      report("robot moved", "m",
             distance(run.frames.back().robot.position_m, run.frames[start].robot.position_m)));
  return out;
}

// E: the robot drives into a wall.
std::vector<Figure> into_wall(const TrialRun& run) {
  std::vector<Figure> out;
  const int start = index_of_k(run, 0), stop = drive_end(run);
  if (start < 0 || stop < start + 15) return out;
  double contact_t = kNaN;
  for (int i = start + 1; i <= stop; ++i) {
    const double before = forward_speed(run.frames[i - 1]), now = forward_speed(run.frames[i]);
    if (before > 0.1 && now < 0.5 * before) {
      contact_t = run.frames[i].t_s - run.frames[start].t_s;
      break;
    }
  }
  double pushing = 0;
  for (int i = stop - 14; i <= stop; ++i) pushing += run.frames[i].robot_velocity_mps.norm() / 15;
  const TrialFrame& end = run.frames[stop];
  out.push_back(report("contact t", "s", contact_t));
  out.push_back(report("end x", "m", end.robot.position_m.x));
  out.push_back(report("end y", "m", end.robot.position_m.y));
  out.push_back(report("end heading", "deg", end.robot.heading_rad * 180.0 / 3.14159265358979));
  out.push_back(report("pushing v", "m/s", pushing));
  return out;
}

bool inside_field(Vec2 p, const FieldGeometry& f) {
  return std::abs(p.x) <= f.half_length_m() + f.goal_depth_m && std::abs(p.y) <= f.half_width_m();
}

// First frame at or after 1 s.
int one_second(const TrialRun& run) {
  for (std::size_t i = 0; i < run.frames.size(); ++i)
    if (run.frames[i].t_s >= 1.0 - 1e-9) return static_cast<int>(i);
  return -1;
}

std::string number(double v) {
  if (std::isnan(v)) return "-";
  if (std::abs(v) < 1e-6) return "0";  // and no "-0"
  if (v != 0.0 && std::abs(v) < 0.0005) return fmt::format("{:.1e}", v);
  return fmt::format("{:.3g}", v);
}

bool is_position_error(const Figure& f) {
  return f.name.find("err 1s") != std::string::npos;
}

std::string cell(const FigureComparison& c) {
  if (std::isnan(c.recorded_mean) && std::isnan(c.ours.value)) return "";
  const char* mark = !c.judged ? "" : c.pass ? " ok" : c.excused.empty() ? " FAIL" : " known";
  if (is_position_error(c.ours)) return number(c.ours.value) + mark;  // recorded: 0 by definition
  std::string recorded = number(c.recorded_mean);
  const double spread = c.recorded_max - c.recorded_min;
  if (spread > 0.01 * std::max(std::abs(c.recorded_mean), 1e-3))
    recorded += " (" + number(c.recorded_min) + ".." + number(c.recorded_max) + ")";
  return recorded + " / " + number(c.ours.value) + mark;
}

}  // namespace

std::vector<Figure> measure_trial(const TrialRun& run) {
  switch (run.group()) {
    case 'A': return step_response(run);
    case 'B': return switching(run);
    case 'C': return ball_alone(run);
    case 'D': return robot_and_ball(run);
    case 'E': return into_wall(run);
    default: return {};
  }
}

bool TrialComparison::pass() const {
  return std::all_of(figures.begin(), figures.end(),
                     [](const FigureComparison& f) { return f.pass || !f.excused.empty(); });
}

const std::vector<KnownDeviation>& known_deviations() {
  static const std::vector<KnownDeviation> list = {
      {"D4_spin50_ball_side", "ball err 1s",
       "FIRASim's ball leaves the spinning robot's wheel at 0.39 m/s and then loses a quarter of "
       "that within 4 frames, sliding and spinning after a 3D contact with the wheel's rim; our "
       "2D ball leaves at the same peak speed and direction (both checked) and keeps it, so after "
       "1 s it is about 8 cm further along the same line"},
  };
  return list;
}

std::vector<TrialComparison> compare_with_recordings(const std::vector<TrialRun>& recorded,
                                                     const PhysicsSettings& settings,
                                                     const FieldGeometry& field) {
  std::map<std::string, std::vector<const TrialRun*>> by_trial;
  std::vector<std::string> order;
  for (const TrialRun& r : recorded) {
    if (by_trial[r.trial].empty()) order.push_back(r.trial);
    by_trial[r.trial].push_back(&r);
  }
  std::vector<TrialComparison> out;
  for (const std::string& trial : order) {
    const std::vector<const TrialRun*>& reps = by_trial[trial];
    const TrialRun ours = replay_trial(*reps.front(), settings, field);
    std::vector<Figure> figures = measure_trial(ours);
    std::vector<std::vector<Figure>> theirs;
    for (const TrialRun* r : reps) theirs.push_back(measure_trial(*r));

    // Where our robot and ball are after 1 s, against the nearest repetition.
    const int at = one_second(ours);
    double robot_err = kNaN, ball_err = kNaN;
    std::vector<double> robot_zero, ball_zero;  // the recorded side: 0 by definition
    for (const TrialRun* r : reps) {
      if (at < 0 || static_cast<std::size_t>(at) >= r->frames.size()) continue;
      const TrialFrame &o = ours.frames[at], &f = r->frames[at];
      if (inside_field(f.robot.position_m, field)) {
        const double e = distance(o.robot.position_m, f.robot.position_m);
        robot_err = std::isnan(robot_err) ? e : std::min(robot_err, e);
      }
      if (inside_field(f.ball_m, field)) {
        const double e = distance(o.ball_m, f.ball_m);
        ball_err = std::isnan(ball_err) ? e : std::min(ball_err, e);
      }
    }
    figures.push_back(absolute("robot err 1s", "m", robot_err, 0.03));
    figures.push_back(absolute("ball err 1s", "m", ball_err, 0.03));

    TrialComparison tc{trial, static_cast<int>(reps.size()), {}};
    for (std::size_t i = 0; i < figures.size(); ++i) {
      FigureComparison c;
      c.ours = figures[i];
      const bool is_error = is_position_error(figures[i]);
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
      int count = 0;
      for (const std::vector<Figure>& t : theirs) {
        const double v = is_error ? 0.0 : (i < t.size() ? t[i].value : kNaN);
        if (std::isnan(v) || (is_error && std::isnan(figures[i].value))) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
        ++count;
      }
      c.recorded_mean = count > 0 ? sum / count : kNaN;
      c.recorded_min = count > 0 ? lo : kNaN;
      c.recorded_max = count > 0 ? hi : kNaN;
      c.judged = c.ours.check != Check::kReport && count > 0 && !std::isnan(c.ours.value);
      if (c.judged) {
        const double tolerance =
            c.ours.check == Check::kAbsolute
                ? c.ours.bound
                : std::max(c.ours.bound * std::abs(c.recorded_mean), c.ours.floor);
        const double outside =
            std::max({0.0, c.recorded_min - c.ours.value, c.ours.value - c.recorded_max});
        c.pass = outside <= tolerance;
      } else if (c.ours.check != Check::kReport && (count > 0) != !std::isnan(c.ours.value)) {
        // One side has the thing (a bounce, a braking), the other not: that is a failure too.
        c.judged = true;
        c.pass = false;
      }
      if (!c.pass) {
        for (const KnownDeviation& d : known_deviations())
          if (d.trial == trial && d.figure == c.ours.name) c.excused = d.reason;
      }
      tc.figures.push_back(c);
    }
    out.push_back(std::move(tc));
  }
  return out;
}

std::string format_comparison(const std::vector<TrialComparison>& trials, bool markdown) {
  std::string text;
  int checks = 0, passed = 0, trials_passed = 0;
  std::vector<std::string> excuses;
  for (char group : std::string("ABCDE?")) {
    std::vector<const TrialComparison*> rows;
    for (const TrialComparison& t : trials) {
      const char g = t.trial.empty() ? '?' : t.trial.front();
      if (g == group || (group == '?' && std::string("ABCDE").find(g) == std::string::npos))
        rows.push_back(&t);
    }
    if (rows.empty()) continue;
    // The columns: every figure of the group that some trial has, in the order measured.
    std::vector<std::string> columns;
    for (const TrialComparison* t : rows)
      for (const FigureComparison& f : t->figures)
        if (std::find(columns.begin(), columns.end(), f.ours.name) == columns.end())
          columns.push_back(f.ours.name);
    std::erase_if(columns, [&](const std::string& name) {
      for (const TrialComparison* t : rows)
        for (const FigureComparison& f : t->figures)
          if (f.ours.name == name && !cell(f).empty()) return false;
      return true;
    });
    std::vector<std::vector<std::string>> table;
    std::vector<std::string> header = {"trial"};
    for (const std::string& c : columns) {
      std::string unit;
      for (const TrialComparison* t : rows)
        for (const FigureComparison& f : t->figures)
          if (f.ours.name == c) unit = f.ours.unit;
      header.push_back(unit.empty() ? c : c + " (" + unit + ")");
    }
    header.push_back("result");
    table.push_back(header);
    for (const TrialComparison* t : rows) {
      std::vector<std::string> row = {t->trial};
      for (const std::string& c : columns) {
        std::string value;
        for (const FigureComparison& f : t->figures) {
          if (f.ours.name != c) continue;
          value = cell(f);
          if (f.judged) {
            ++checks;
            passed += f.pass ? 1 : 0;
          }
          if (f.judged && !f.pass && !f.excused.empty())
            excuses.push_back(t->trial + " " + f.ours.name + ": " + f.excused);
        }
        row.push_back(value);
      }
      row.push_back(t->pass() ? "pass" : "FAIL");
      trials_passed += t->pass() ? 1 : 0;
      table.push_back(row);
    }
    const std::string title = group == 'A'   ? "A. Step responses"
                              : group == 'B' ? "B. Command switching"
                              : group == 'C' ? "C. Ball alone"
                              : group == 'D' ? "D. Robot and ball"
                              : group == 'E' ? "E. Robot into a wall"
                                             : "Other trials";
    text += (markdown ? "### " : "") + title + "\n\n";
    std::vector<std::size_t> width(header.size(), 0);
    for (const auto& row : table)
      for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
    for (std::size_t r = 0; r < table.size(); ++r) {
      std::string line;
      for (std::size_t i = 0; i < table[r].size(); ++i) {
        if (markdown)
          line += "| " + table[r][i] + " ";
        else
          line += fmt::format("{:<{}}  ", table[r][i], width[i]);
      }
      while (!markdown && !line.empty() && line.back() == ' ') line.pop_back();
      text += line + (markdown ? "|\n" : "\n");
      if (markdown && r == 0) {
        for (std::size_t i = 0; i < table[r].size(); ++i) text += "|---";
        text += "|\n";
      }
    }
    text += "\n";
  }
  text += fmt::format(
      "Cells: recorded mean (min..max over the repetitions when they differ) / ours, but for the "
      "position errors after 1 s (ours to the nearest repetition); ok, FAIL or known (a known "
      "deviation, below) on each judged figure.\n{} of {} trials pass, {} of {} checks.\n",
      trials_passed, trials.size(), passed, checks);
  if (!excuses.empty()) text += markdown ? "\nKnown deviations:\n\n" : "\nKnown deviations:\n";
  for (const std::string& e : excuses) text += (markdown ? "- " : "  ") + e + "\n";
  return text;
}

}  // namespace vsss::sim
