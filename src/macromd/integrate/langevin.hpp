#pragma once
// Langevin thermostat for preparation stages: every free particle feels, besides its other
// forces,
//   F_i = -m_i v_i / tau_d + sqrt(2 m_i T / (tau_d dt)) xi_i,
// a friction with damping time tau_d (tau) and a random force whose strength balances it at the
// temperature T (epsilon / k_B, fluctuation-dissipation). xi_i are standard normal numbers from
// the counter-based generator keyed by (seed, particle id, step, kLangevin): they do not depend
// on the order particles are stored in, the thread count or the rank count, and each particle
// is written by one thread only, so runs are bitwise identical for any number of threads.
//
// v_i is leap-frog's stored v(n-1/2). For a free particle the half-step kinetic temperature
// then settles at T / (1 - dt / 2 tau_d), but the whole-step velocity v(n), the mean of the two
// half steps that observers see, has exactly <m v^2> = T per component. Without other forces
// the temperature relaxes as T(t) = T + (T(0) - T) exp(-2 t / tau_d).
#include <cstdint>

#include "macromd/core/system.hpp"

namespace macromd {

template <int D>
void add_langevin_forces(System<D>& system, double temperature, double damping, double dt,
                         std::uint64_t seed);

}  // namespace macromd
