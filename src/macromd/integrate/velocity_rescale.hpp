#pragma once
#include <vector>
// Velocity rescaling, the simplest thermostat, for preparation stages: the thermal part of the
// free particles' velocities (relative to their centre of mass) is scaled so that their
// temperature, 2 K_th / (D N - D), equals the target. It acts on leap-frog's half-step
// velocities, which is the usual approximation; sums run serially in index order, so the result
// does not depend on the thread count.
#include "macromd/core/system.hpp"

namespace macromd {

// `groups`, when not empty, says per group whether it is thermostatted (free groups only);
// their centre of mass is removed as a whole.
template <int D>
void rescale_velocities(System<D>& system, double target_temperature,
                        const std::vector<char>& groups = {});

}  // namespace macromd
