#pragma once
// The scenario's [output] section turned into observers, and checked before anything is
// written: formats and columns not available yet, or two outputs writing the same file, are
// input errors.
#include "macromd/engine/simulation.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

void validate_outputs(const Scenario& scenario);

// Switches on the engine's contact analysis when an output needs it (a trajectory column
// coordination or damage, or [output] fragments); a contact distance the box cannot hold is an
// InputError at output.contact_distance.
template <int D>
void enable_damage_tracking(Simulation<D>& sim, const Scenario& scenario);

}  // namespace macromd
