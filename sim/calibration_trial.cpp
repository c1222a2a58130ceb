#include "sim/calibration_trial.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string_view>

#include "sim/physics_world.h"

namespace vsss::sim {
namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// The columns a trial CSV must have, in the order Columns::index keeps them.
constexpr std::string_view kColumns[] = {
    "trial",        "rep",           "k",         "t_sim_s",         "sent_L_radps",
    "sent_R_radps", "robot_x_m",     "robot_y_m", "robot_theta_rad", "robot_vx_mps",
    "robot_vy_mps", "robot_w_radps", "ball_x_m",  "ball_y_m",        "ball_vx_mps",
    "ball_vy_mps"};
enum Column {
  kTrial,
  kRep,
  kK,
  kTime,
  kSentL,
  kSentR,
  kRobotX,
  kRobotY,
  kRobotTheta,
  kRobotVx,
  kRobotVy,
  kRobotW,
  kBallX,
  kBallY,
  kBallVx,
  kBallVy,
  kColumnCount
};

// Where each required column sits in this file's header; empty when one is missing.
std::optional<std::vector<std::size_t>> column_positions(std::string_view header) {
  if (!header.empty() && header.back() == '\r') header.remove_suffix(1);
  const std::vector<std::string_view> names = split_commas(header);
  std::vector<std::size_t> at;
  for (std::string_view wanted : kColumns) {
    const auto it = std::find(names.begin(), names.end(), wanted);
    if (it == names.end()) return std::nullopt;
    at.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  return at;
}

bool is_trial_csv(const std::string& path) {
  std::ifstream in(path);
  std::string header;
  return std::getline(in, header) && column_positions(header).has_value();
}

}  // namespace

const TrialFrame* TrialRun::frame(int k) const {
  for (const TrialFrame& f : frames)
    if (f.k == k) return &f;
  return nullptr;
}

std::vector<TrialRun> read_trial_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  const auto at = column_positions(line);
  if (!at) {
    std::string list;
    for (std::string_view c : kColumns) list += (list.empty() ? "" : ", ") + std::string(c);
    throw std::runtime_error(path + ":1: not a trial CSV: the header needs " + list);
  }
  std::vector<TrialRun> runs;
  std::map<std::pair<std::string, int>, std::size_t> index;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string_view> cells = split_commas(line);
    const auto fail = [&](const std::string& what) {
      return std::runtime_error(path + ":" + std::to_string(line_no) + ": " + what);
    };
    const auto cell = [&](Column c) -> std::string_view {
      const std::size_t i = (*at)[c];
      if (i >= cells.size()) throw fail("missing column " + std::string(kColumns[c]));
      return cells[i];
    };
    const auto number = [&](Column c) {
      const std::string_view text = cell(c);
      double value = 0.0;
      const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (err != std::errc{} || end != text.data() + text.size())
        throw fail(std::string(kColumns[c]) + " '" + std::string(text) + "' is not a number");
      return value;
    };
    const std::string trial(cell(kTrial));
    const int rep = static_cast<int>(number(kRep));
    auto [it, added] = index.try_emplace({trial, rep}, runs.size());
    if (added) runs.push_back(TrialRun{trial, rep, {}});
    TrialFrame f;
    f.k = static_cast<int>(number(kK));
    f.t_s = number(kTime);
    if (!cell(kSentL).empty() || !cell(kSentR).empty())
      f.sent = WheelCommand{number(kSentL), number(kSentR)};
    f.robot = Pose{{number(kRobotX), number(kRobotY)}, number(kRobotTheta)};
    f.robot_velocity_mps = {number(kRobotVx), number(kRobotVy)};
    f.robot_turn_radps = number(kRobotW);
    f.ball_m = {number(kBallX), number(kBallY)};
    f.ball_velocity_mps = {number(kBallVx), number(kBallVy)};
    TrialRun& run = runs[it->second];
    if (!run.frames.empty() && f.k != run.frames.back().k + 1)
      throw fail(trial + " rep " + std::to_string(rep) + ": frame k = " + std::to_string(f.k) +
                 " after k = " + std::to_string(run.frames.back().k) +
                 " (frames must be in order)");
    run.frames.push_back(f);
  }
  return runs;
}

std::vector<TrialRun> read_trial_directory(const std::string& dir) {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".csv" &&
        is_trial_csv(entry.path().string()))
      paths.push_back(entry.path().string());
  }
  if (paths.empty()) throw std::runtime_error(dir + ": no trial CSV (group_A.csv's columns) here");
  std::sort(paths.begin(), paths.end());  // directory order is not portable
  std::vector<TrialRun> all;
  for (const std::string& p : paths) {
    std::vector<TrialRun> runs = read_trial_csv(p);
    all.insert(all.end(), std::make_move_iterator(runs.begin()),
               std::make_move_iterator(runs.end()));
  }
  std::stable_sort(all.begin(), all.end(), [](const TrialRun& a, const TrialRun& b) {
    return a.trial != b.trial ? a.trial < b.trial : a.rep < b.rep;
  });
  return all;
}

int replay_start_k(const TrialRun& recorded) {
  return recorded.group() == 'C' ? 4 : 0;
}

TrialRun replay_trial(const TrialRun& recorded, const PhysicsSettings& settings,
                      const FieldGeometry& field) {
  const int k0 = replay_start_k(recorded);
  const TrialFrame* start = recorded.frame(k0);
  if (start == nullptr || recorded.frames.size() < 2)
    throw std::runtime_error(recorded.trial + ": no frame k = " + std::to_string(k0));
  PhysicsSettings s = settings;
  const TrialFrame &first = recorded.frames.front(), &last = recorded.frames.back();
  s.frame_dt_s = (last.t_s - first.t_s) / static_cast<double>(last.k - first.k);

  PhysicsWorld world(field, s);
  // Out of the way as in FIRASim: beyond the +y wall, where nothing in the field reaches them.
  for (int i = 0; i < 2 * s.robots_per_team; ++i) {
    const TeamColor team = i < s.robots_per_team ? TeamColor::Blue : TeamColor::Yellow;
    const int id = i % s.robots_per_team;
    if (team == TeamColor::Blue && id == 0) continue;
    world.place_robot(team, id, Pose{{-0.6 + 0.2 * i, field.half_width_m() + 0.30}, 0.0});
  }
  world.place_robot(TeamColor::Blue, 0, start->robot);
  world.place_ball(start->ball_m, start->ball_velocity_mps);

  TrialRun ours{recorded.trial, recorded.rep, {}};
  const auto record = [&](const TrialFrame& like) {
    const BodyState robot = world.robot(TeamColor::Blue, 0), ball = world.ball();
    TrialFrame f;
    f.k = like.k;
    f.t_s = like.t_s;
    f.sent = like.sent;
    f.robot = robot.pose;
    f.robot_velocity_mps = robot.velocity_mps;
    f.robot_turn_radps = robot.angular_velocity_radps;
    f.ball_m = ball.pose.position_m;
    f.ball_velocity_mps = ball.velocity_mps;
    ours.frames.push_back(f);
  };
  // Before the start, the recording as it is (the robot at rest, commands (0, 0)).
  for (const TrialFrame& f : recorded.frames)
    if (f.k < k0) ours.frames.push_back(f);
  record(*start);
  for (std::size_t i = static_cast<std::size_t>(start - recorded.frames.data());
       i + 1 < recorded.frames.size(); ++i) {
    world.set_command(TeamColor::Blue, 0, recorded.frames[i].sent.value_or(WheelCommand{}));
    world.step();
    record(recorded.frames[i + 1]);
  }
  return ours;
}

}  // namespace vsss::sim
