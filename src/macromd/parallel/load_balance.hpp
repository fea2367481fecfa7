#pragma once
// Load balance by shifting the faces of the processor grid (as LAMMPS's `balance ... shift`):
// along each axis cut into several slabs, the faces move so that every slab holds about the
// same cost, the sum over its particles of 1 + the length of the particle's neighbour row (its
// pairs; 0 before the first list). The cost is an integer count, so its histogram is summed
// over the ranks exactly, and every rank finds the same faces from it: the decomposition, and
// with it the results, depends only on the state, never on timing.
//
// Along axis d with P slabs, the particles' costs are binned over the box in B bins of width at
// most a sixteenth of `range` (cutoff + skin); face c (0 < c < P) is the first bin edge at which
// the running total reaches c / P of the whole. Slabs stay at least `range` wide (the halo and
// migration talk only to the next rank): faces closer than that are pushed apart, upwards from
// the lower box face, then downwards from the upper one. The faces of an axis are the same for
// every row of ranks along it (a tensor-product grid), so a rank's neighbours stay its grid
// neighbours.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "macromd/core/particles.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/processor_grid.hpp"

namespace macromd {

// Collective. The faces along every axis of `grid` that balance `cost` (one per owned particle
// of `particles`); an axis with one slab keeps none.
template <int D>
[[nodiscard]] std::array<std::vector<double>, D> balanced_faces(const Communicator& comm,
                                                                const ProcessorGrid<D>& grid,
                                                                const Particles<D>& particles,
                                                                std::span<const std::int64_t> cost,
                                                                double range);

// max / mean of `values` (1 when all are equal or all zero).
[[nodiscard]] double imbalance_of(std::span<const double> values);

}  // namespace macromd
