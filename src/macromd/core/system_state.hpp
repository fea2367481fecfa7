#pragma once
// The state of a System that changes during a run, as a checkpoint keeps it: the clock, the
// particles (core/particles.hpp), what groups and walls carry from step to step (a stage may
// hold them still; walls move and keep books) and which bonds have broken. What does not change
// (the box, species, pair table, group motion rules, bond parameters) comes from the scenario
// again on resume; read_system_state checks that it matches in shape (as many groups, walls and
// bonds), so that a checkpoint of another scenario is refused rather than misread.
#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"

namespace macromd {

template <int D>
void write_system_state(StateWriter& out, const System<D>& system);
// Throws RunError when the bytes do not fit `system`.
template <int D>
void read_system_state(StateReader& in, System<D>& system);

}  // namespace macromd
