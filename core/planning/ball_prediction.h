// Where the ball will be: the linear prediction of the source design's "Predictive RRT to Ball"
// and "Goal Predict" behaviours. Pure functions of their arguments.
#pragma once
#include <optional>
#include <utility>

#include "core/geometry/field_geometry.h"
#include "core/geometry/vec2.h"

namespace vsss {

struct BallPrediction {
  Vec2 position_m;
  Vec2 velocity_mps;
};

// The ball `horizon_s` seconds ahead, rolling in a straight line and slowing at a constant
// `friction_mps2` (0 = constant speed) until it stops. With `wall_bounces`, it reflects
// elastically off the side walls (y = +-(W/2 - ball radius)), the corner triangles, and the end
// walls outside the goal mouth; once past an end line through the mouth it is a goal and rolls
// on undeflected.
BallPrediction predict_ball(const FieldGeometry& field, Vec2 position_m, Vec2 velocity_mps,
                            double horizon_s, double friction_mps2, bool wall_bounces);

// Where the ball's straight line (constant velocity) crosses the vertical line x = line_x_m, if it
// is moving toward it: {y in metres, time in seconds from now}. Nullopt when it moves away or
// parallel to the line.
std::optional<std::pair<double, double>> ball_line_crossing(Vec2 position_m, Vec2 velocity_mps,
                                                            double line_x_m);

}  // namespace vsss
