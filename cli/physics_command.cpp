// `vsss physics compare DATA_DIR [--profile NAME] [--markdown]`: our physics against recorded
// calibration trials (FIRASim's, or a team's own robots' in the same CSV format), trial by trial.
#include <fmt/core.h>

#include "cli/commands.h"
#include "sim/calibration_comparison.h"
#include "sim/physics_profile.h"

namespace vsss::cli {

namespace {

struct PhysicsOptions {
  std::string data_dir;
  std::string profile = "firasim";
  bool markdown = false;
};

}  // namespace

void add_physics_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<PhysicsOptions>();
  CLI::App* physics = app.add_subcommand("physics", "The simulator's physics: compare");
  physics->require_subcommand(1);
  CLI::App* compare = physics->add_subcommand(
      "compare",
      "Replay every trial of DATA_DIR (group_*.csv, tests/data/firasim-calibration/README.md) in "
      "our physics and print the recorded figures beside ours, with the acceptance bounds");
  compare->add_option("data_dir", o->data_dir, "Directory of trial CSVs")->required();
  std::string names;
  for (const std::string& n : sim::physics_profile_names())
    names += (names.empty() ? "" : " | ") + n;
  compare->add_option("--profile", o->profile, "Physics profile: " + names);
  compare->add_flag("--markdown", o->markdown, "Markdown tables (for docs/physics.md)");
  compare->callback([o, &run] {
    run = [o] {
      const sim::PhysicsSettings settings = sim::physics_profile(o->profile);
      const auto trials = sim::read_trial_directory(o->data_dir);
      const auto compared = sim::compare_with_recordings(trials, settings, FieldGeometry{});
      fmt::print("Profile {}, {} trials from {}\n\n{}", o->profile, compared.size(), o->data_dir,
                 sim::format_comparison(compared, o->markdown));
      return 0;
    };
  });
}

}  // namespace vsss::cli
