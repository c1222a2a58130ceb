#include "core/positioning/positioning_file.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>

#include "core/config_error.h"
#include "core/geometry/angle.h"
#include "core/positioning/positioning_text.h"

namespace vsss {

namespace {

constexpr std::array<const char*, 5> kFieldNames = {"ball_x_m", "ball_y_m", "robot_x_m",
                                                    "robot_y_m", "robot_heading_deg"};

using positioning_detail::number_text;
using positioning_detail::point_text;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

// from_chars is locale-independent (a German locale must not turn "0.5" into an error); it
// rejects a leading '+', which people do write.
bool parse_number(std::string_view s, double& out) {
  if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::vector<PositioningSample> parse_positioning_samples(const std::string& text,
                                                         const std::string& origin,
                                                         const FieldGeometry& field) {
  std::vector<PositioningSample> samples;
  int mirror_line = 0;  // the line of `mirror y`, 0 when absent
  const std::string_view all(text);
  std::size_t pos = 0;
  for (int line_no = 1; pos <= all.size(); ++line_no) {
    std::size_t end = all.find('\n', pos);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(pos, end - pos);
    pos = end + 1;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    const std::string where = origin + ":" + std::to_string(line_no) + ": ";

    if (fields[0] == "mirror") {
      if (fields.size() != 2 || fields[1] != "y") {
        std::string directive;
        for (const auto f : fields) {
          if (!directive.empty()) directive += ' ';
          directive += f;
        }
        throw ConfigError(where + "unknown directive '" + directive +
                          "'; the one directive is 'mirror y'");
      }
      if (mirror_line != 0)
        throw ConfigError(where + "'mirror y' repeated (first at line " +
                          std::to_string(mirror_line) + ")");
      mirror_line = line_no;
      continue;
    }

    if (fields.size() != kFieldNames.size())
      throw ConfigError(where + "expected 5 numbers (ball_x_m ball_y_m robot_x_m robot_y_m " +
                        "robot_heading_deg), found " + std::to_string(fields.size()) + " fields");
    std::array<double, 5> v{};
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!parse_number(fields[i], v[i]))
        throw ConfigError(where + "'" + std::string(fields[i]) + "' is not a number (" +
                          kFieldNames[i] + ")");
      if (!std::isfinite(v[i]))
        throw ConfigError(where + kFieldNames[i] + " is " + std::string(fields[i]) +
                          "; every value must be finite");
    }
    PositioningSample s;
    s.ball_m = {v[0], v[1]};
    s.robot = {{v[2], v[3]}, wrap_angle_rad(deg_to_rad(v[4]))};
    s.line = line_no;
    const std::string limits = " is outside the field (" + number_text(field.length_m) + " x " +
                               number_text(field.width_m) + " m, corners cut, plus " +
                               number_text(kPositioningFieldTolerance_m) + " m)";
    if (!field.contains(s.ball_m, -kPositioningFieldTolerance_m))
      throw ConfigError(where + "ball " + point_text(s.ball_m) + limits);
    if (!field.contains(s.robot.position_m, -kPositioningFieldTolerance_m))
      throw ConfigError(where + "robot " + point_text(s.robot.position_m) + limits);
    samples.push_back(s);
  }

  if (mirror_line != 0) {
    for (const auto& s : samples)
      if (s.ball_m.y < 0.0)
        throw ConfigError(
            origin + ":" + std::to_string(s.line) + ": ball y " + number_text(s.ball_m.y) +
            " < 0 with 'mirror y' (line " + std::to_string(mirror_line) +
            "): calibrate the top half (y >= 0), the bottom half is its mirror image");
    const std::size_t n = samples.size();
    for (std::size_t i = 0; i < n; ++i) {
      PositioningSample m = samples[i];
      // A ball on the axis is its own mirror: its copy would be a duplicate.
      if (m.ball_m.y == 0.0) continue;
      m.ball_m.y = -m.ball_m.y;
      m.robot.position_m.y = -m.robot.position_m.y;
      m.robot.heading_rad = wrap_angle_rad(-m.robot.heading_rad);
      m.mirrored = true;
      samples.push_back(m);
    }
  }
  return samples;
}

}  // namespace vsss
