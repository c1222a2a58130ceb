// The view module: `vsss view` (docs/viewer.md), a match log in a browser. The log is loaded once
// (LoadedLog: inspector, timeline, summary), the JSON API answers requests from it (ViewerApi),
// a followed log is polled for new frames (FollowedLog), and an HTTP server carries the API and the
// page, whose files are built into the binary.
#pragma once
#include "view/followed_log.h"
#include "view/loaded_log.h"
#include "view/match_timeline.h"
#include "view/page_assets.h"
#include "view/viewer_api.h"
#include "view/viewer_server.h"
