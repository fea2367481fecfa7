#pragma once
// The SI units of a scenario from its [units] section (docs/units.md): given directly, or
// derived from a macroscopic description of one body by matching its Lennard-Jones crystal's
// sound speed or Young's modulus (analysis/lattice_elasticity.hpp) to the real material's.
#include <optional>
#include <string>

#include "macromd/analysis/lattice_elasticity.hpp"
#include "macromd/core/units.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

struct UnitsReport {
  UnitSystem units;
  bool derived = false;  // from a macroscopic description (the fields below are set)
  std::string body, species;
  std::string matched;                 // "sound speed" or "Young's modulus"
  double matched_si = 0.0;             // m/s or Pa, as given
  double matched_reduced = 0.0;        // the crystal's value, sigma/tau or epsilon/sigma^D
  double body_spacing = 0.0;           // the body's lattice spacing, sigma
  double body_extent = 0.0;            // the body's extent along x, sigma (size given), else 0
  double spacing_si = 0.0;             // m
  double particle_mass_si = 0.0;       // kg, one particle of the body
  double volume_si = 0.0;              // m^3 of material per particle
  double density_si = 0.0;             // kg/m^3, as given
  double zero_pressure_spacing = 0.0;  // sigma: where the crystal is at rest
  LatticeElasticity crystal;           // at the zero-pressure spacing
};

// nullopt without [units]. Throws InputError at the [units] key at fault: a `size` that does
// not fit the body's shape (an unbounded shape, or a vector whose axes give different sigmas,
// beyond 1e-6 relative), or a crystal whose constants cannot be computed.
[[nodiscard]] std::optional<UnitsReport> scenario_units(const Scenario& scenario);

}  // namespace macromd
