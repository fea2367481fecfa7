#pragma once
// Initial velocities: Maxwell-Boltzmann at temperature T (k_B = 1), each component drawn as
// sqrt(T/m) * N(0,1) from the counter-based generator keyed by (seed, particle id), then the
// centre-of-mass velocity of the selected particles removed and the set rescaled so that its
// temperature, with D N - D degrees of freedom, is exactly T.
#include <cstdint>
#include <functional>

#include "macromd/core/system.hpp"

namespace macromd {

// Sets the velocities of the owned particles for which `selected(i)` holds (all if empty).
template <int D>
void assign_temperature(System<D>& system, double temperature, std::uint64_t seed,
                        const std::function<bool(std::size_t)>& selected = {});

}  // namespace macromd
