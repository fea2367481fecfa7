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
//
// ThermoOptions switch the conventions ([output] thermo_norm, thermo_com; docs/file-formats.md):
//   norm extensive: energies are sums over the particles, not divided by N;
//   com kept (LAMMPS's `compute temp` on group all): T = 2 K / (D N - D) and
//                P = (2 K + W) / (D V) with K the kinetic energy of every particle (free, fixed
//                and tools), their velocities as they are.
// The potential energy splits into the force terms' shares (ThermoOptions::term_energies):
//   pair_energy (pair loop), bond_energy (springs, less the pair energy of the bonded pairs
//   they exclude), wall_energy (Lennard-Jones walls), gravity_energy (m g . r terms);
//   they sum to potential_energy.
// Per body (ThermoOptions::bodies, group indices): K_b = sum m v^2 / 2 (normalised as the
// energies are, by the total N, as LAMMPS normalises `compute ke` of a group), T_b = 2 K_b' /
// (D n_b - D) with K_b' relative to the body's centre-of-mass velocity (com removed) or K_b
// (kept), the centre of mass sum m r / M of the stored (wrapped) positions, and its velocity.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/core/term_energy.hpp"
#include "macromd/observe/fragments.hpp"
#include "macromd/observe/tool_ledger.hpp"

namespace macromd {

struct ThermoOptions {
  bool extensive = false;          // thermo_norm = "extensive"
  bool com_removed = true;         // thermo_com = "removed"
  std::vector<int> bodies;         // groups with per-body columns
  std::vector<std::string> names;  // their names, for column headers
  // The force field's energies by term at the step measured (ForceField::record_term_energies);
  // null: the per-term columns are 0.
  std::shared_ptr<const TermEnergies> term_energies;
};

template <int D>
struct BodyThermo {
  double kinetic_energy = 0.0;
  double temperature = 0.0;
  Vec<D> com{};
  Vec<D> com_velocity{};
};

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
  // potential_energy's shares by force term (same normalisation)
  double pair_energy = 0.0, bond_energy = 0.0, wall_energy = 0.0, gravity_energy = 0.0;
  std::vector<BodyThermo<D>> bodies;  // one per ThermoOptions::bodies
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
                                       const NoDeduce<Columns<D>>& velocity,
                                       const ThermoOptions& options = {});

}  // namespace macromd
