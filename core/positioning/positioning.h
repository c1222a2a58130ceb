// The positioning module: where a robot stands as a function of the ball position, from
// user-calibrated samples blended over a Delaunay triangulation (Akiyama & Noda 2007). Used by
// the assistant (config/positioning/assistant.txt) and by the main while the ball is in the ally
// goal area (config/positioning/main_wait.txt). File format: docs/positioning-format.md.
#pragma once
#include "core/positioning/delaunay_positioning.h"
#include "core/positioning/positioning_file.h"
#include "core/positioning/positioning_sample.h"
