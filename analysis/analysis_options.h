// What an analysis may be asked to vary: the budget, the windows and the distances behind the
// definitions in docs/analysis.md. The defaults are the ones the report uses.
#pragma once
#include "core/clock/match_timing.h"

namespace vsss::analysis {

struct AnalysisOptions {
  // Timing budget of one team tick (docs/architecture.md, "Budget"): a tick is over budget when its
  // total is strictly more than this, as `vsss replay info` counts it.
  double budget_ms = kTickBudgetMs;
  int worst_ticks = 10;  // the slowest ticks kept per team, worst first

  // A role switch undone (the robot back in the role it left) within this time is a flicker.
  double flicker_window_s = 0.5;

  // Possession: a team has the ball when its robot nearest the ball is within this distance
  // (robot centre to ball centre; a 7.5 cm robot touching the ball is 6 to 8 cm away) and
  // nearer than the other team's nearest robot by more than contested_margin_m.
  double control_distance_m = 0.10;
  double contested_margin_m = 0.02;

  // A robot "touches" the ball when its centre is within this distance of the ball's; the
  // last touch names the scorer of a goal and the shooter of a shot.
  double touch_distance_m = 0.10;
  double scorer_window_s = 3.0;  // a goal's scorer touched the ball at most this long before

  // Shots on goal: the ball at least this fast, toward a goal, and predicted (straight line) to
  // cross that goal line between the posts within shot_horizon_s. Frames that qualify belong to
  // one attempt unless more than shot_gap_s separates them.
  double shot_min_speed_mps = 0.5;
  double shot_horizon_s = 1.5;
  double shot_gap_s = 0.1;
  double shot_scored_window_s = 1.0;  // a goal this soon after an attempt's last frame is its own
  // Ball velocity, when the frame gives none, is the displacement over the last 3 frames; a
  // faster one is a teleport (ball placement) or a vision jump, never a shot.
  double max_ball_speed_mps = 6.0;

  // Distance travelled: a step between consecutive frames faster than this is a vision jump
  // (noise, a lost robot found again, a robot placed by the referee), not travel: it is skipped.
  double max_robot_speed_mps = 3.0;

  double heatmap_cell_m = 0.05;  // side of a square cell of the ball heat map

  // Behaviour quality (docs/analysis.md, "Behaviour quality"): counted over GAME_ON frames only.
  // A robot's velocity is the least-squares slope of its positions over a window centred on the
  // frame, so that vision noise averages out instead of adding up.
  // Direction reversals: the velocity along the heading, over reversal_window_s, goes from beyond
  // +reversal_speed_mps to beyond -reversal_speed_mps or back (noise around 0 never crosses
  // both); the commanded direction, (left + right) / 2 of the wheel command, likewise between
  // +-reversal_command_radps (5 rad/s on both wheels: about 0.1 m/s).
  double reversal_window_s = 0.2;
  double reversal_speed_mps = 0.05;
  double reversal_command_radps = 5.0;
  // Still: the speed over still_window_s is below still_speed_mps. Stationary near the ball: still
  // with its centre within near_ball_m of the ball's.
  double still_window_s = 0.5;
  double still_speed_mps = 0.02;
  double near_ball_m = 0.15;
  // Stuck: over the last stuck_window_s the robot stayed within stuck_max_travel_m of where it was
  // (positions averaged over stuck_smoothing_s) and turned less than stuck_max_turn_rad, while a
  // wheel was commanded faster than stuck_command_radps in at least stuck_command_fraction of the
  // window's frames. Only for a team with traces (the commands).
  double stuck_window_s = 1.0;
  double stuck_max_travel_m = 0.01;
  double stuck_max_turn_rad = 0.35;
  double stuck_smoothing_s = 0.1;
  double stuck_command_radps = 5.0;
  double stuck_command_fraction = 0.8;
  // Against a wall: the robot's square body within wall_margin_m of touching a wall.
  double wall_margin_m = 0.01;
  // Jam: two or more robots (any teams) within jam_distance_m of each other (centres; 7.5 cm
  // robots touching are 7.5 to 10.6 cm apart), all slower than jam_speed_mps (over
  // still_window_s), for at least jam_min_duration_s.
  double jam_distance_m = 0.12;
  double jam_speed_mps = 0.05;
  double jam_min_duration_s = 1.0;
  // The team's acceptance, drawn on the quality figure: direction reversals per robot under this
  // many a minute, and no robot stuck more than this share of the match (percent) on average.
  double reversals_limit_per_min = 20.0;
  double stuck_limit_pct = 5.0;
};

}  // namespace vsss::analysis
