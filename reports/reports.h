// The reports module (docs/reports.md): a match's report (CSV tables, PNG figures, index.html),
// single field frames and behaviour trees of a log on demand, and match videos. Everything it
// draws comes from the analysis (analysis/analysis.h) and from re-execution (replay/).
#pragma once
#include "reports/frame_renderer.h"
#include "reports/graphviz_renderer.h"
#include "reports/match_video.h"
#include "reports/report.h"
