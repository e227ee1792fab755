// Loads a case for a subcommand: a bundled case name or a JSON case file. Throws
// catenaria::InputError with every problem found (one per line) when it cannot be used.
#pragma once

#include <string>

#include "model/simulation_case.hpp"

namespace catenaria::cli {

SimulationCase loadCase(const std::string& nameOrPath);

}  // namespace catenaria::cli
