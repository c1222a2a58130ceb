// The planning module: collision-free paths for a robot's centre (OMPL RRT / RRT-Connect behind
// a small interface) and the linear ball prediction that behaviours plan toward.
#pragma once
#include "core/planning/ball_prediction.h"
#include "core/planning/planning_problem.h"
#include "core/planning/rrt_planner.h"
