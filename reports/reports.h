// The reports module (docs/reports.md): a match's report (CSV tables, PNG figures, index.html),
// single field frames and behaviour trees of a log on demand. Everything it draws comes from the
// analysis (analysis/analysis.h) and from re-execution (replay/). Match videos are the library
// vsss_reports_video of this folder (reports/match_video.h), which alone links OpenCV.
#pragma once
#include "reports/frame_renderer.h"
#include "reports/graphviz_renderer.h"
#include "reports/report.h"
