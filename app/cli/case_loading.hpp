// Loads a case for a subcommand: a bundled case name or a JSON case file. Throws
// catenaria::InputError with every problem found (one per line) when it cannot be used.
#pragma once

#include <string>

#include "model/simulation_case.hpp"

namespace catenaria::cli {

// nameOrPath: a JSON case file, or a case name looked up in the catalogue at dbPath (empty:
// the user's catalogue) and then among the bundled cases.
SimulationCase loadCase(const std::string& nameOrPath, const std::string& dbPath = "");

}  // namespace catenaria::cli
