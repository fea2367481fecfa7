#pragma once
// What a scenario takes from its imported files at load time, so that the resolved scenario
// says it and every later check sees it (docs/scenario.md, `[box] from` and `import`):
//   - `[box] from = "BODY"`: lo and hi from that body's LAMMPS data file (its xlo xhi ...) or
//     extended XYZ file (Lattice, and Origin when written). Bounds written next to `from` must
//     agree with the file along periodic axes (a box a little off would make a seam) and hold it
//     along the others.
//   - `import.masses = "file"`: each imported type's mass becomes its species' mass; with the
//     default "species", a file mass that differs is a warning at its Masses line.
// Also which atoms of a data file a body takes (`import.types`, `import.ids`).
#include "macromd/io/lammps_data.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// Registered with scenario/parse.hpp's set_import_resolver, so load_scenario calls it after the
// bodies are read. Fills scenario.box from `box.from`, applies or checks imported masses, and
// appends warnings to scenario.warnings. Throws InputError at the scenario key at fault.
void resolve_imports(Scenario& scenario);

// Whether `atom` is one of the atoms that `import` selects by type and id.
[[nodiscard]] bool import_selects(const ImportSpec& import, const LammpsAtom& atom);

// The species index that LAMMPS type `type` of `import` maps to: species_map, else the species
// named by the number, else the type-th species; -1 when none.
[[nodiscard]] int species_of_type(const Scenario& scenario, const ImportSpec& import, int type);

}  // namespace macromd
