#pragma once
// The scenario's [output] section turned into observers, and checked before anything is
// written: formats and columns not available yet, or two outputs writing the same file, are
// input errors.
#include "macromd/engine/simulation.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

void validate_outputs(const Scenario& scenario);

}  // namespace macromd
