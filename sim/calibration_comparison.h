// Our physics against recorded trials (sim/calibration_trial.h), figure by figure: what each
// trial's group measures (the figures of tests/data/firasim-calibration/README.md), the same code
// applied to the recording and to our replay, and the acceptance bound of each checked figure.
// The calibration test and `vsss physics compare` share it.
#pragma once
#include <string>
#include <vector>

#include "sim/calibration_trial.h"

namespace vsss::sim {

// How a figure is judged against the recorded range [min, max] over the repetitions.
enum class Check {
  kReport,    // shown, not judged
  kRelative,  // within `bound` x |recorded mean| of the range (or `floor` when that is smaller)
  kAbsolute,  // within `bound` of the range, in the figure's unit
};

struct Figure {
  std::string name;  // short, for a table column
  std::string unit;
  double value = 0.0;  // NaN when the trial has no such thing (no bounce, no braking, ...)
  Check check = Check::kReport;
  double bound = 0.0;
  double floor = 0.0;
};

// The figures of one run, in a fixed order for its group; the position errors are added by
// compare_with_recordings().
std::vector<Figure> measure_trial(const TrialRun& run);

struct FigureComparison {
  Figure ours;  // name, unit, value and how it is judged
  double recorded_mean = 0.0, recorded_min = 0.0, recorded_max = 0.0;
  bool judged = false;  // a checked figure with values on both sides
  bool pass = true;
  std::string excused;  // a failure known_deviations() explains: why
};

struct TrialComparison {
  std::string trial;
  int repetitions = 0;
  std::vector<FigureComparison> figures;
  bool pass() const;  // every judged figure passes or is excused
};

// Figures of FIRASim's trials that our model does not reproduce, each with the reason; they are
// still judged and shown, but their failure does not fail the trial. docs/physics.md lists them.
struct KnownDeviation {
  std::string trial;
  std::string figure;
  std::string reason;
};
const std::vector<KnownDeviation>& known_deviations();

// Replays the first repetition of every trial with `settings` and compares it with all the
// repetitions. Adds to every trial "robot err 1s" and "ball err 1s": the distance (m) from our
// robot and ball, in the first frame at or after 1 s, to the nearest repetition's, within 0.03 m
// (each only while the recorded body is inside the field).
std::vector<TrialComparison> compare_with_recordings(const std::vector<TrialRun>& recorded,
                                                     const PhysicsSettings& settings,
                                                     const FieldGeometry& field);

// One table per group (a row per trial, a column per figure, "recorded / ours" in each cell, a
// mark on each judged one), then how many checks passed. Markdown or aligned plain text.
std::string format_comparison(const std::vector<TrialComparison>& trials, bool markdown);

}  // namespace vsss::sim
