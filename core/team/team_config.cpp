#include "core/team/team_config.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/behaviours/behaviours.h"
#include "core/config_error.h"

namespace vsss {

namespace {

using nlohmann::json;

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ConfigError(p.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Reads the numbers of one section into their fields; an unknown key is an error (a typo must
// not silently fall back to a default).
class Section {
 public:
  Section(const json& root, const char* name, std::string origin, std::vector<std::string>& errors)
      : name_(name), origin_(std::move(origin)), errors_(errors) {
    if (root.contains(name)) {
      node_ = &root[name];
      if (!node_->is_object()) {
        errors_.push_back(origin_ + ": \"" + name_ + "\" must be an object");
        node_ = nullptr;
      }
    }
  }
  ~Section() {
    if (!node_) return;
    for (const auto& [k, v] : node_->items())
      if (std::find(used_.begin(), used_.end(), k) == used_.end())
        errors_.push_back(origin_ + ": unknown key \"" + name_ + "." + k + "\"");
  }
  template <class T>
  void read(const char* key, T& out) {
    used_.push_back(key);
    if (!node_ || !node_->contains(key)) return;
    const json& v = (*node_)[key];
    try {
      if constexpr (std::is_same_v<T, bool>) {
        if (!v.is_boolean()) throw std::runtime_error("expected true or false");
        out = v.get<bool>();
      } else if constexpr (std::is_integral_v<T>) {
        if (!v.is_number_integer()) throw std::runtime_error("expected an integer");
        out = v.get<T>();
      } else if constexpr (std::is_floating_point_v<T>) {
        if (!v.is_number()) throw std::runtime_error("expected a number");
        out = v.get<T>();
      } else {
        out = v.get<T>();
      }
    } catch (const std::exception& e) {
      errors_.push_back(origin_ + ": \"" + name_ + "." + key + "\": " + e.what());
    }
  }
  const json* node() const { return node_; }

 private:
  std::string name_, origin_;
  std::vector<std::string>& errors_;
  const json* node_ = nullptr;
  std::vector<std::string> used_;
};

// One list of placement spots: [{"x_m": .., "y_m": .., "heading_rad": .., "from": ..}, ...].
void read_spots(const json& section, const char* key, const std::string& origin,
                SetPiecePlacement::Spots& out, std::vector<std::string>& errors) {
  if (!section.contains(key)) return;
  const std::string where = origin + ": \"placement." + key + "\"";
  const json& list = section[key];
  if (!list.is_array() || list.empty()) {
    errors.push_back(where + " must be a non-empty list of spots");
    return;
  }
  SetPiecePlacement::Spots spots;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& j = list[i];
    const std::string at = fmt::format("{}[{}]", where, i);
    if (!j.is_object()) {
      errors.push_back(at + " must be an object {\"x_m\", \"y_m\", \"heading_rad\", \"from\"}");
      continue;
    }
    PlacementSpot spot;
    bool ok = true;
    for (const auto& [k, v] : j.items()) {
      if (k == "from") {
        const auto anchor =
            v.is_string() ? placement_anchor_from_string(v.get<std::string>()) : std::nullopt;
        if (anchor) {
          spot.anchor = *anchor;
        } else {
          errors.push_back(at +
                           ".from must be one of \"field\", \"own_goal_line\", "
                           "\"enemy_penalty_mark\", \"free_ball_kicker\"");
          ok = false;
        }
      } else if (k == "x_m" || k == "y_m" || k == "heading_rad") {
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
          errors.push_back(at + "." + k + ": expected a number");
          ok = false;
          continue;
        }
        (k == "x_m"   ? spot.offset_m.x
         : k == "y_m" ? spot.offset_m.y
                      : spot.heading_rad) = v.get<double>();
      } else {
        errors.push_back(at + ": unknown key \"" + k + "\"");
        ok = false;
      }
    }
    if (ok) spots.push_back(spot);
  }
  out = std::move(spots);
}

SetPiecePlacement read_placement(const json& root, const std::string& origin,
                                 const FieldGeometry& field, std::vector<std::string>& errors) {
  SetPiecePlacement p = SetPiecePlacement::defaults();
  if (!root.contains("placement")) return p;
  const json& section = root["placement"];
  if (!section.is_object()) {
    errors.push_back(origin + ": \"placement\" must be an object");
    return p;
  }
  const std::pair<const char*, SetPiecePlacement::Spots*> lists[] = {
      {"kickoff_ours", &p.kickoff_ours},
      {"kickoff_theirs", &p.kickoff_theirs},
      {"penalty_kick_ours", &p.penalty_kick_ours},
      {"penalty_kick_theirs", &p.penalty_kick_theirs},
      {"goal_kick_ours", &p.goal_kick_ours},
      {"goal_kick_theirs", &p.goal_kick_theirs},
      {"free_ball_attacking", &p.free_ball_attacking},
      {"free_ball_defending", &p.free_ball_defending}};
  for (const auto& [key, spots] : lists) read_spots(section, key, origin, *spots, errors);
  for (const auto& [k, v] : section.items())
    if (std::none_of(std::begin(lists), std::end(lists),
                     [&](const auto& l) { return k == l.first; }))
      errors.push_back(origin + ": unknown key \"placement." + k + "\"");
  // Every spot must land on the field (a goal mouth counts), for every case it is used in.
  for (const Foul foul : {Foul::Kickoff, Foul::PenaltyKick, Foul::GoalKick, Foul::FreeBall})
    for (const bool ours : {true, false})
      for (const Quadrant q : {Quadrant::Q1, Quadrant::Q2, Quadrant::Q3, Quadrant::Q4})
        for (const Pose& spot : placement_spots(p, field, foul, ours, q))
          if (!field.contains(spot.position_m) &&
              !(std::abs(spot.position_m.x) <= field.half_length_m() + field.goal_depth_m &&
                std::abs(spot.position_m.y) < field.goal_width_m / 2)) {
            errors.push_back(fmt::format(
                "{}: placement for {} puts a robot at ({:.3f}, {:.3f}) m, off the field", origin,
                to_string(foul), spot.position_m.x, spot.position_m.y));
            return p;
          }
  return p;
}

}  // namespace

TeamConfig team_config_from_files(const ConfigFiles& files, const std::string& origin,
                                  const FieldGeometry& field, ObsoleteNodeKeys obsolete) {
  TeamConfig cfg;
  cfg.origin = origin;
  cfg.files = files;
  cfg.field = field;
  const std::string strategy_path = origin + "/" + kStrategyFile;
  const auto it = files.find(kStrategyFile);
  if (it == files.end()) throw ConfigError(strategy_path + ": missing");
  json root;
  try {
    root = json::parse(it->second);
  } catch (const json::parse_error& e) {
    throw ConfigError(strategy_path + ": " + e.what());
  }
  if (!root.is_object()) throw ConfigError(strategy_path + ": must be a JSON object");

  std::vector<std::string> errors;
  std::map<std::string, std::string> tree_files, positioning_files;
  {
    Section s(root, "trees", strategy_path, errors);
    for (const char* k : {"goalkeeper", "main", "assistant"}) s.read(k, tree_files[k]);
  }
  {
    Section s(root, "positioning", strategy_path, errors);
    for (const char* k : {"assistant", "main_wait"}) s.read(k, positioning_files[k]);
  }
  {
    Section s(root, "coach", strategy_path, errors);
    std::vector<std::string> formation;
    s.read("formation", formation);
    if (!formation.empty()) {
      cfg.coach.formation.clear();
      for (const std::string& r : formation) {
        if (const auto role = role_from_string(r))
          cfg.coach.formation.push_back(*role);
        else
          errors.push_back(strategy_path + ": unknown role \"" + r + "\" in coach.formation");
      }
    }
    s.read("switch_margin_s", cfg.coach.switch_margin_s);
    s.read("goalkeeper_switch_margin_m", cfg.coach.goalkeeper_switch_margin_m);
    s.read("min_role_time_s", cfg.coach.min_role_time_s);
    s.read("cruise_speed_mps", cfg.coach.cruise_speed_mps);
    s.read("turn_speed_radps", cfg.coach.turn_speed_radps);
    s.read("approach_behind_ball_m", cfg.coach.approach_behind_ball_m);
    s.read("around_ball_detour_m", cfg.coach.around_ball_detour_m);
  }
  {
    Section s(root, "control", strategy_path, errors);
    DriveSettings& c = cfg.control;
    s.read("wheel_radius_m", c.wheel_radius_m);
    s.read("half_track_m", c.half_track_m);
    s.read("max_wheel_radps", c.max_wheel_radps);
    s.read("max_speed_mps", c.max_speed_mps);
    s.read("heading_gain", c.heading_gain);
    s.read("max_turn_radps", c.max_turn_radps);
    s.read("lookahead_m", c.lookahead_m);
    s.read("arrive_radius_m", c.arrive_radius_m);
    s.read("slow_radius_m", c.slow_radius_m);
    s.read("align_tolerance_rad", c.align_tolerance_rad);
  }
  {
    Section s(root, "planning", strategy_path, errors);
    PlannerSettings& p = cfg.planning;
    std::string algorithm = p.algorithm == PlannerSettings::Algorithm::Rrt ? "RRT" : "RRTConnect";
    s.read("algorithm", algorithm);
    if (algorithm == "RRT")
      p.algorithm = PlannerSettings::Algorithm::Rrt;
    else if (algorithm == "RRTConnect")
      p.algorithm = PlannerSettings::Algorithm::RrtConnect;
    else
      errors.push_back(strategy_path + ": planning.algorithm must be \"RRT\" or \"RRTConnect\"");
    s.read("max_iterations", p.max_iterations);
    s.read("range_m", p.range_m);
    s.read("goal_bias", p.goal_bias);
    s.read("goal_tolerance_m", p.goal_tolerance_m);
    s.read("shortcut", p.shortcut);
  }
  {
    Section s(root, "behaviour", strategy_path, errors);
    BehaviourSettings& b = cfg.behaviour;
    s.read("robot_clearance_m", b.robot_clearance_m);
    s.read("obstacle_radius_m", b.obstacle_radius_m);
    s.read("ball_obstacle_radius_m", b.ball_obstacle_radius_m);
    s.read("max_rrt_calls_per_robot", b.max_rrt_calls_per_robot);
    s.read("own_goal_area_keep_out_m", b.own_goal_area_keep_out_m);
    s.read("own_goal_area_exit_margin_m", b.own_goal_area_exit_margin_m);
    s.read("stuck_window_s", b.progress.window_s);
    s.read("stuck_travel_m", b.progress.max_travel_m);
    s.read("stuck_drive_radps", b.progress.min_drive_radps);
    s.read("stuck_driving_share", b.progress.min_driving_share);
    s.read("recovery_s", b.progress.recovery_s);
  }
  {
    // The world model (core/world/world_model.h; the models, the numbers and the rules are in
    // docs/world-model.md). Sigmas are standard deviations: measurement noise is what vision
    // reports, process noise the white acceleration the filters allow between two frames.
    Section s(root, "world", strategy_path, errors);
    WorldModelSettings& w = cfg.world;
    auto check = [&](const char* key, bool ok, const std::string& rule, const auto& value) {
      if (!ok)
        errors.push_back(strategy_path + ": world." + key + " must be " + rule + " (is " +
                         json(value).dump() + ")");
    };
    auto positive = [&](const char* key, double& out) {
      s.read(key, out);
      check(key, std::isfinite(out) && out > 0.0, "a number > 0", out);
    };
    auto frames = [&](const char* key, int& out, int lo, int hi) {
      s.read(key, out);
      check(key, out >= lo && out <= hi,
            "an integer from " + std::to_string(lo) + " to " + std::to_string(hi), out);
    };
    frames("max_frames_unseen", w.max_frames_unseen, 0, 600);
    s.read("field_margin_m", w.field_margin_m);
    check("field_margin_m", std::isfinite(w.field_margin_m) && w.field_margin_m >= 0.0,
          "a number >= 0", w.field_margin_m);
    // Camera frames between capture and delivery, and between sending a wheel command and its
    // first effect (FIRASim: 2): the state is predicted ahead by their sum.
    frames("vision_latency_frames", w.vision_latency_frames, 0, kMaxHorizonFrames);
    frames("command_delay_frames", w.command_delay_frames, 0, kMaxHorizonFrames);
    if (w.horizon_frames() > kMaxHorizonFrames)
      errors.push_back(strategy_path +
                       ": world.vision_latency_frames + world.command_delay_frames must be at "
                       "most " +
                       std::to_string(kMaxHorizonFrames));
    // Each filter restarts every filter_memory_frames (two, staggered): replay's warm start
    // reproduces a frame when it begins that far back (replay/reexecution.cpp).
    frames("filter_memory_frames", w.filter_memory_frames, 10, 3600);
    frames("confirm_frames", w.confirm_frames, 1, 30);
    // The ball: measurement noise of a position and of a source's velocity (FIRASim reports
    // them), process noise, the speed a restarted filter allows for, the gate (chi-square, 2
    // degrees of freedom), the rolling deceleration and the walls' restitution.
    positive("ball_position_sigma_m", w.ball_position_sigma_m);
    positive("ball_velocity_sigma_mps", w.ball_velocity_sigma_mps);
    positive("ball_accel_sigma_mps2", w.ball_accel_sigma_mps2);
    positive("ball_initial_speed_sigma_mps", w.ball_initial_speed_sigma_mps);
    positive("ball_gate_chi2", w.ball_gate_chi2);
    s.read("ball_decel_mps2", w.ball_decel_mps2);
    check("ball_decel_mps2", std::isfinite(w.ball_decel_mps2) && w.ball_decel_mps2 >= 0.0,
          "a number >= 0", w.ball_decel_mps2);
    s.read("ball_wall_restitution", w.ball_wall_restitution);
    check("ball_wall_restitution", w.ball_wall_restitution >= 0.0 && w.ball_wall_restitution <= 1.0,
          "a number from 0 to 1", w.ball_wall_restitution);
    // Robots: the same, with the heading and turn rate (gate: 3 degrees of freedom), and the own
    // robots' wheel acceleration and braking for predicting them under the commands sent.
    positive("robot_position_sigma_m", w.robot_position_sigma_m);
    positive("robot_heading_sigma_rad", w.robot_heading_sigma_rad);
    positive("robot_velocity_sigma_mps", w.robot_velocity_sigma_mps);
    positive("robot_turn_rate_sigma_radps", w.robot_turn_rate_sigma_radps);
    positive("robot_accel_sigma_mps2", w.robot_accel_sigma_mps2);
    positive("robot_angular_accel_sigma_radps2", w.robot_angular_accel_sigma_radps2);
    positive("robot_initial_speed_sigma_mps", w.robot_initial_speed_sigma_mps);
    positive("robot_initial_turn_rate_sigma_radps", w.robot_initial_turn_rate_sigma_radps);
    positive("robot_gate_chi2", w.robot_gate_chi2);
    positive("robot_accel_mps2", w.robot_accel_mps2);
    positive("robot_brake_mps2", w.robot_brake_mps2);
    // Replaced by the Kalman filters; still accepted so that the configurations older match logs
    // carry load (their decisions re-execute differently all the same).
    double velocity_smoothing = 0.0;
    s.read("velocity_smoothing", velocity_smoothing);
  }
  cfg.placement = read_placement(root, strategy_path, field, errors);
  // The own robots' drive model in the world model is the one control drives.
  cfg.world.wheel_radius_m = cfg.control.wheel_radius_m;
  cfg.world.half_track_m = cfg.control.half_track_m;
  bt::ParamDefaults defaults;
  try {
    defaults = node_defaults(it->second, strategy_path);
  } catch (const ConfigError& e) {
    errors.push_back(e.what());
  }
  for (const auto& [k, v] : root.items())
    if (k != "trees" && k != "positioning" && k != "coach" && k != "control" && k != "planning" &&
        k != "behaviour" && k != "world" && k != "placement" && k != "nodes")
      errors.push_back(strategy_path + ": unknown section \"" + k + "\"");

  const auto factory = make_strategy_factory();
  if (obsolete == ObsoleteNodeKeys::Refused)
    check_node_defaults(defaults, factory.vocabulary(), strategy_path, errors);
  const char* role_names[kRoleCount] = {"goalkeeper", "main", "assistant"};
  for (int r = 0; r < kRoleCount; ++r) {
    const std::string& name = tree_files[role_names[r]];
    if (name.empty()) {
      errors.push_back(strategy_path + ": trees." + role_names[r] + " is not set");
      continue;
    }
    const auto f = files.find(name);
    if (f == files.end()) {
      errors.push_back(origin + "/" + name + ": missing");
      continue;
    }
    const bt::LoadResult loaded = factory.load_text(f->second, origin + "/" + name, defaults);
    if (!loaded.ok()) {
      for (const auto& e : loaded.errors) errors.push_back(e.to_string());
      continue;
    }
    cfg.trees[r] = loaded.tree;
  }
  auto load_positions = [&](const char* key) -> std::shared_ptr<const DelaunayPositioning> {
    const std::string& name = positioning_files[key];
    const auto f = files.find(name);
    if (name.empty() || f == files.end()) {
      errors.push_back(origin + "/" + (name.empty() ? std::string("positioning.") + key : name) +
                       ": missing");
      return nullptr;
    }
    try {
      return std::make_shared<const DelaunayPositioning>(
          DelaunayPositioning::parse(f->second, origin + "/" + name, field));
    } catch (const ConfigError& e) {
      errors.push_back(e.what());
      return nullptr;
    }
  };
  cfg.assistant_positions = load_positions("assistant");
  cfg.main_wait_positions = load_positions("main_wait");
  if (!errors.empty()) {
    std::string msg;
    for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
    throw ConfigError(msg);
  }
  return cfg;
}

void check_node_defaults(const bt::ParamDefaults& defaults, const bt::Vocabulary& vocabulary,
                         const std::string& origin, std::vector<std::string>& errors) {
  std::vector<std::string> leaves;
  for (const auto& [name, schema] : vocabulary.leaves()) leaves.push_back(name);
  for (const auto& [leaf, params] : defaults) {
    const bt::LeafSchema* schema = vocabulary.leaf(leaf);
    if (!schema) {
      errors.push_back(origin + ": nodes." + leaf + ": unknown leaf" +
                       bt::did_you_mean(leaf, leaves));
      continue;
    }
    std::vector<std::string> names;
    for (const bt::ParamSpec& p : schema->params) names.push_back(p.name);
    for (const auto& [key, value] : params)
      if (std::find(names.begin(), names.end(), key) == names.end())
        errors.push_back(origin + ": nodes." + leaf + "." + key + ": unknown parameter of " + leaf +
                         bt::did_you_mean(key, names));
  }
}

bt::ParamDefaults node_defaults(const std::string& strategy_json, const std::string& origin) {
  json root;
  try {
    root = json::parse(strategy_json);
  } catch (const json::parse_error& e) {
    throw ConfigError(origin + ": " + e.what());
  }
  bt::ParamDefaults defaults;
  if (!root.is_object() || !root.contains("nodes")) return defaults;
  const json& nodes = root["nodes"];
  if (!nodes.is_object()) throw ConfigError(origin + ": \"nodes\" must be an object");
  for (const auto& [leaf, params] : nodes.items()) {
    if (!params.is_object()) throw ConfigError(origin + ": nodes." + leaf + " must be an object");
    for (const auto& [k, v] : params.items())
      defaults[leaf][k] = v.is_string() ? v.get<std::string>() : v.dump();
  }
  return defaults;
}

TeamConfig load_team_config(const std::string& directory, const FieldGeometry& field) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  ConfigFiles files;
  files[kStrategyFile] = read_file(dir / kStrategyFile);
  json root;
  try {
    root = json::parse(files[kStrategyFile]);
  } catch (const json::parse_error& e) {
    throw ConfigError((dir / kStrategyFile).string() + ": " + e.what());
  }
  // Every file the parameter file names, read now so the config is self-contained.
  for (const char* section : {"trees", "positioning"}) {
    if (!root.contains(section) || !root[section].is_object()) continue;
    for (const auto& [k, v] : root[section].items())
      if (v.is_string()) files[v.get<std::string>()] = read_file(dir / v.get<std::string>());
  }
  return team_config_from_files(files, directory, field, ObsoleteNodeKeys::Refused);
}

void apply_override(ConfigFiles& files, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  json root = json::parse(files.at(kStrategyFile));
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error&) {
    value = text;  // a bare word is a string
  }
  json* node = &root;
  std::stringstream path(key);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(path, part, '.')) parts.push_back(part);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node->is_object())
      throw ConfigError("--set " + key + ": " + parts[i] + " is not a section");
    node = &(*node)[parts[i]];
  }
  if (!node->is_object() && !node->is_null()) throw ConfigError("--set " + key + ": not a section");
  (*node)[parts.back()] = value;
  files[kStrategyFile] = root.dump(2);
}

}  // namespace vsss
