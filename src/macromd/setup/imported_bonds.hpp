#pragma once
// The springs of imported LAMMPS data files' Bonds sections (docs/scenario.md, `import`). Each
// bond type gets k, r0, damping, break strain and LJ exclusion from `import.bond_types`, else
// k = 2 K and r0 from the file's Bond Coeffs (LAMMPS bond_style harmonic, E = K (r - r0)^2,
// against core/bond.hpp's E = 1/2 k (r - r0)^2). A bond whose two atoms are imported by different
// bodies takes the settings of the body that holds its first atom.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "macromd/core/bond.hpp"
#include "macromd/io/lammps_data.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// Where an imported atom went: its particle id and the body (index into scenario.bodies).
struct ImportedAtom {
  std::int64_t particle_id;
  int body;
};

// The bonds of `data` (the file every body in `atoms` imported from), with the particle ids of
// `atoms` (file id -> where it went). A bond with only one of its atoms imported is refused at
// the bond's file:line (the other atom is missing from the run); a bond with neither is left
// out (its part of the file is not used). Throws InputError at the import table when a bond type
// has no coefficients. Adds each bond to the count of the body that holds its first atom.
[[nodiscard]] std::vector<Bond> imported_bonds(
    const Scenario& scenario, const LammpsData& data,
    const std::unordered_map<std::int64_t, ImportedAtom>& atoms, std::vector<std::size_t>& counts);

}  // namespace macromd
