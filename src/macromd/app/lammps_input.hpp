#pragma once
// `macromd from-lammps`: a LAMMPS input script translated into a scenario (docs/from-lammps.md),
// for the subset macro-scale users write: units lj, dimension, boundary, atom_style atomic, bond,
// molecular or full, lattice/region block/create_box/create_atoms (app/lammps_lattice.hpp) or
// read_data, mass, group (type, id, region, subtract), set ... type, velocity set, pair_style
// lj/cut, mie/cut, morse, zero and hybrid with pair_coeff and pair_modify shift yes, bond_style
// harmonic with bond_coeff, special_bonds lj 0 1 1, neighbor/neigh_modify, timestep, fix nve,
// setforce 0 0 0, move linear, gravity, viscous, langevin (statistically equivalent only),
// wall/reflect, the walls of force/wall_kinds.hpp with a LAMMPS counterpart (wall/lj93,
// wall/lj126, wall/harmonic), enforce2d, fix_modify energy/virial, thermo, thermo_style,
// thermo_modify norm, run, dump (with dump_modify sort/format), write_dump, include, and variables
// `${name}` / `$x` set by `variable` (index, string, equal with a number) or given on the command
// line. Every other command is refused at its line, naming it; nothing is dropped silently.
//
// Atoms become bodies by what moves them: a `fix move linear` group is a tool, a `setforce 0 0 0`
// group (at rest) or atoms no fix integrates are fixed, the rest (integrated by `fix nve`) free.
// Each body takes its atoms from the data file by id (`import.ids`) and keeps their ids
// (`import.keep_ids`), every type T is species "typeT", and thermo follows LAMMPS's conventions
// (`thermo_com = "kept"`).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "macromd/io/lammps_data.hpp"

namespace macromd {

// A translated input: the scenario, and the data file it imports when the script made or changed
// its atoms (create_atoms, set, velocity set), to be written as `data_name` in the scenario's
// folder before the scenario is read.
struct LammpsTranslation {
  std::string scenario;
  std::optional<LammpsData> data;
  std::string data_name;
  // Where the translated run will not follow LAMMPS step for step, and why (file:line: ...).
  std::vector<std::string> warnings;
};

// The scenario TOML for the LAMMPS input at `input_path`, with `variables` (from -var) set
// first. `scenario_dir` is the folder the scenario will be written to: the data file's path is
// written relative to it. Throws InputError at the input's file:line:column for a command outside
// the subset or a malformed one. With `statistical`, `velocity ... create` becomes the free
// body's temperature (statistically equivalent only); otherwise it is refused.
[[nodiscard]] LammpsTranslation translate_lammps_input(
    const std::string& input_path, const std::map<std::string, std::string>& variables,
    const std::string& scenario_dir, bool statistical = false);

}  // namespace macromd
