// Named sets of physics settings: "firasim", fitted to FIRASim's recordings (the default
// PhysicsSettings, docs/physics.md), and "legacy", the model and numbers the simulator had
// before that calibration, kept so that older results can be reproduced and compared.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "sim/physics_settings.h"

namespace vsss::sim {

// std::invalid_argument naming the known profiles for any other name.
PhysicsSettings physics_profile(std::string_view name);
std::vector<std::string> physics_profile_names();

}  // namespace vsss::sim
