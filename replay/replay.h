// The replay module: read a match log (MatchLogReader) and re-execute the strategy core over
// its recorded frames to verify it, diff another configuration against it, or regenerate what
// the log does not store; inspect a frame (one model, rendered as text or JSON); which goal
// each team defended at each frame; rewrite an older log in the current format.
#pragma once
#include "replay/frame_inspection.h"
#include "replay/inspection_json.h"
#include "replay/inspection_text.h"
#include "replay/log_summary.h"
#include "replay/log_upgrade.h"
#include "replay/match_log_reader.h"
#include "replay/recorded_sides.h"
#include "replay/reexecution.h"
#include "replay/step_session.h"
