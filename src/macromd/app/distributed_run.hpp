#pragma once
// What `macromd run` does differently on several ranks (docs/engine.md, "Distributed runs"): it
// chooses the processor grid (or takes --processors), before any work and on every rank alike.
#include <array>
#include <string>

#include "macromd/engine/simulation.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/processor_grid.hpp"

namespace macromd {

// The processor dims for `ranks`: `processors` ("PxQ[xR]") if given, else the grid of least
// halo surface. Throws InputError if the box cannot be cut so.
template <int D>
[[nodiscard]] std::array<int, D> processor_dims(const System<D>& system, double skin, int ranks,
                                                const std::string& processors);

// Sets `sim` up as this rank of comm's ranks; returns the grid.
template <int D>
ProcessorGrid<D> distribute_simulation(Simulation<D>& sim, const Communicator& comm,
                                       const std::string& processors);

}  // namespace macromd
