// The replay module: read a match log (MatchLogReader) and re-execute the strategy core over
// its recorded frames to verify it, diff another configuration against it, or regenerate what
// the log does not store.
#pragma once
#include "replay/match_log_reader.h"
#include "replay/reexecution.h"
#include "replay/step_session.h"
