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
#include "core/team/config_schema.h"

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

// One ConfigError listing every error, one a line; nothing when there is none.
void throw_if_any(const std::vector<std::string>& errors) {
  if (errors.empty()) return;
  std::string msg;
  for (const auto& e : errors) msg += (msg.empty() ? "" : "\n") + e;
  throw ConfigError(msg);
}

// strategy.json parsed; a syntax error or a number out of range (1e999) is a ConfigError naming
// the file and, for the number, the key it was given for.
json parse_strategy_json(const std::string& text, const std::string& origin) {
  std::vector<std::string> keys;  // the keys from the root to the value being parsed
  const auto track = [&](int, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (event == E::object_start || event == E::array_start) keys.emplace_back();
    if (event == E::key) keys.back() = parsed.get<std::string>();
    if ((event == E::object_end || event == E::array_end) && !keys.empty()) keys.pop_back();
    return true;
  };
  try {
    return json::parse(text, track);
  } catch (const json::out_of_range& e) {
    std::string at;
    for (const std::string& k : keys)
      if (!k.empty()) at += (at.empty() ? "" : ".") + k;
    throw ConfigError(origin + ": " + (at.empty() ? "" : at + ": ") + e.what());
  } catch (const json::exception& e) {
    throw ConfigError(origin + ": " + e.what());
  }
}

// strategy.json's value for `key`, or nullopt with the reason when it is not of the key's type.
std::optional<ConfigValue> config_value(const json& v, const ConfigKey& key, std::string& why) {
  using Type = ConfigKey::Type;
  switch (key.type) {
    case Type::Number:
      if (v.is_number()) return v.get<double>();
      why = "expected a number";
      break;
    case Type::Integer:
      // A whole number beyond int64 saturates, and the range check names it; never wraps.
      if (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(INT64_MAX))
        return std::int64_t(INT64_MAX);
      if (v.is_number_integer()) return v.get<std::int64_t>();
      why = "expected an integer";
      break;
    case Type::Boolean:
      if (v.is_boolean()) return v.get<bool>();
      why = "expected true or false";
      break;
    case Type::FileName:
    case Type::Choice:
      if (v.is_string()) return v.get<std::string>();
      why = "expected a string";
      break;
    case Type::Roles:
      if (v.is_array() &&
          std::all_of(v.begin(), v.end(), [](const json& e) { return e.is_string(); }))
        return v.get<std::vector<std::string>>();
      why = "expected a list of role names";
      break;
  }
  return std::nullopt;
}

// Every section of the schema (config_schema.h): each value type-checked, range-checked and set;
// an unknown key is an error naming the nearest valid ones (a typo must not silently fall back to
// a default); every problem is listed.
StrategyValues read_sections(const json& root, const std::string& origin,
                             std::vector<std::string>& errors) {
  StrategyValues values;
  for (const std::string_view name : config_sections()) {
    const std::string section(name);
    if (!root.contains(section)) continue;
    const json& node = root[section];
    if (!node.is_object()) {
      errors.push_back(origin + ": \"" + section + "\" must be an object");
      continue;
    }
    std::vector<std::string> keys;
    for (const ConfigKey& k : config_schema())
      if (k.section == name) keys.emplace_back(k.key);
    for (const auto& [key, v] : node.items()) {
      const ConfigKey* k = find_config_key(name, key);
      if (!k) {
        errors.push_back(origin + ": unknown key \"" + section + "." + key + "\"" +
                         bt::did_you_mean(key, keys));
        continue;
      }
      std::string why;
      const auto value = config_value(v, *k, why);
      if (value) why = k->check(*value);
      if (!why.empty()) {
        errors.push_back(origin + ": " + k->path() + " " +
                         (value ? why : "must be " + k->rule() + " (" + why + ")"));
        continue;
      }
      k->set(values, *value);
    }
  }
  const WorldModelSettings& w = values.world;
  if (w.horizon_frames() > kMaxHorizonFrames)
    errors.push_back(origin +
                     ": world.vision_latency_frames + world.command_delay_frames must be at most " +
                     std::to_string(kMaxHorizonFrames));
  return values;
}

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
    // k is captured by an init-capture: clang 14 cannot capture a structured binding.
    if (std::none_of(std::begin(lists), std::end(lists),
                     [&k = k](const auto& l) { return k == l.first; }))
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

StrategyValues strategy_values(const std::string& strategy_json, const std::string& origin) {
  const json root = parse_strategy_json(strategy_json, origin);
  if (!root.is_object()) throw ConfigError(origin + ": must be a JSON object");
  std::vector<std::string> errors;
  StrategyValues values = read_sections(root, origin, errors);
  throw_if_any(errors);
  return values;
}

TeamConfig team_config_from_files(const ConfigFiles& files, const std::string& origin,
                                  const FieldGeometry& field, ObsoleteNodeKeys obsolete) {
  TeamConfig cfg;
  cfg.origin = origin;
  cfg.files = files;
  cfg.field = field;
  const std::string strategy_path = origin + "/" + kStrategyFile;
  const auto it = files.find(kStrategyFile);
  if (it == files.end()) throw ConfigError(strategy_path + ": missing");
  const json root = parse_strategy_json(it->second, strategy_path);
  if (!root.is_object()) throw ConfigError(strategy_path + ": must be a JSON object");

  std::vector<std::string> errors;
  const StrategyValues values = read_sections(root, strategy_path, errors);
  cfg.coach = values.coach;
  cfg.control = values.control;
  cfg.planning = values.planning;
  cfg.behaviour = values.behaviour;
  cfg.world = values.world;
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
  std::vector<std::string> sections{"placement", "nodes"};
  for (const std::string_view name : config_sections()) sections.emplace_back(name);
  for (const auto& [k, v] : root.items())
    if (std::find(sections.begin(), sections.end(), k) == sections.end())
      errors.push_back(strategy_path + ": unknown section \"" + k + "\"" +
                       bt::did_you_mean(k, sections));

  const auto factory = make_strategy_factory();
  if (obsolete == ObsoleteNodeKeys::Refused)
    check_node_defaults(defaults, factory.vocabulary(), strategy_path, errors);
  const char* role_names[kRoleCount] = {"goalkeeper", "main", "assistant"};
  const std::string* tree_files[kRoleCount] = {&values.goalkeeper_tree, &values.main_tree,
                                               &values.assistant_tree};
  for (int r = 0; r < kRoleCount; ++r) {
    const std::string& name = *tree_files[r];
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
  auto load_positions = [&](const char* key,
                            const std::string& name) -> std::shared_ptr<const DelaunayPositioning> {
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
  cfg.assistant_positions = load_positions("assistant", values.assistant_positions);
  cfg.main_wait_positions = load_positions("main_wait", values.main_wait_positions);
  throw_if_any(errors);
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
    for (const auto& [key, value] : params) {
      // key is captured by an init-capture: clang 14 cannot capture a structured binding.
      const auto spec =
          std::find_if(schema->params.begin(), schema->params.end(),
                       [&key = key](const bt::ParamSpec& p) { return p.name == key; });
      if (spec == schema->params.end()) {
        errors.push_back(origin + ": nodes." + leaf + "." + key + ": unknown parameter of " + leaf +
                         bt::did_you_mean(key, names));
        continue;
      }
      // Checked here too, so that a leaf no tree uses yet cannot hide a bad value.
      const auto v = bt::parse_param(spec->type, value);
      const std::string why = v ? spec->check(*v) : "must be " + spec->rule();
      if (!why.empty()) errors.push_back(origin + ": nodes." + leaf + "." + key + " " + why);
    }
  }
}

bt::ParamDefaults node_defaults(const std::string& strategy_json, const std::string& origin) {
  const json root = parse_strategy_json(strategy_json, origin);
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
  const json root = parse_strategy_json(files[kStrategyFile], (dir / kStrategyFile).string());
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
  json root = parse_strategy_json(files.at(kStrategyFile), kStrategyFile);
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
