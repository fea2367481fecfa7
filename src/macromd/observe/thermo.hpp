#pragma once
// Global thermodynamic observables at a whole step (reduced units, k_B = 1):
//   kinetic energy   K = sum m v^2 / 2 over all owned particles, with v the whole-step velocity;
//   temperature      T = 2 K_th / n_dof, where K_th is the kinetic energy of the free particles
//                    relative to their centre-of-mass velocity and n_dof = D N_free - D
//                    (the centre-of-mass motion removes D degrees of freedom);
//   pressure         P = (2 K_th + W) / (D V), with W = sum over pairs of r_ij . f_ij (the
//                    virial) and V the box volume (area in 2D);
//   momentum         sum m v over all owned particles.
// The potential energy and the virial include the Lennard-Jones walls (force/wall_force.hpp).
// Energies are reported per particle (divided by N), as LAMMPS does with `thermo_modify norm yes`.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/observe/fragments.hpp"
#include "macromd/observe/tool_ledger.hpp"

namespace macromd {

template <int D>
struct Thermo {
  std::int64_t step = 0;
  double time = 0.0;
  std::int64_t n = 0;
  double temperature = 0.0;
  double kinetic_energy = 0.0;    // per particle
  double potential_energy = 0.0;  // per particle
  double total_energy = 0.0;      // per particle
  double pressure = 0.0;
  Vec<D> momentum{};
  std::int64_t lost = 0;
  std::int64_t neighbor_rebuilds = 0;
  std::int64_t bonds_broken = 0;      // springs broken so far (System::broken_bonds)
  std::vector<ToolAccount<D>> tools;  // filled by the thermo log from the engine's ledger
  std::vector<Wall> walls;            // analytic walls with their force and work
  // Filled by the thermo log when the run counts fragments ([output] fragments = true).
  std::optional<FragmentCount> fragments;
};

// `velocity` are the whole-step velocities of the owned particles; per-particle energies and
// virials must have been tallied at this step. Sums run serially in index order, so the result
// does not depend on the thread count.
template <int D>
[[nodiscard]] Thermo<D> measure_thermo(const System<D>& system,
                                       const NoDeduce<Columns<D>>& velocity);

}  // namespace macromd
