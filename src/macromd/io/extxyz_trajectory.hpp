#pragma once
// Extended XYZ trajectory: every frame appended to one file (default `trajectory.extxyz`), the
// format of ASE and OVITO (see io/extxyz.hpp). Per frame:
//
//   60
//   Lattice="10 0 0 0 8 0 0 0 1" Properties=species:S:1:type_name:S:1:pos:R:3:id:I:1:velo:R:3
//     Origin="-2 1 0" Step=20 Time=0.1 pbc="T F F"
//   X metal -1.25 3.5 0 7 0.01 -0.02 0
//
// - Particles are sorted by id, so the k-th atom line is the same particle in every frame.
// - Lattice holds the box lengths (a = Lx x, b = Ly y, c = Lz z; in 2D c = (0 0 1)), Origin its
//   lower corner (OVITO reads it; ASE keeps it in Atoms.info), pbc the periodic axes (2D: the
//   third is F). Positions are absolute, three columns even in 2D (z = 0), so that ASE and OVITO
//   read 2D frames without a special case; velocities and forces likewise.
// - Species: ASE accepts only chemical symbols in `species` and fails on any other label, while
//   OVITO takes any. So `species` holds the species names when every one of them is spelled as a
//   chemical symbol ("Cu", "Ar"), and "X" (ASE's dummy element) for every particle otherwise; the
//   names themselves are always in `type_name`. All or nothing, so that a mixture "A"/"B" does not
//   become X and boron. `species` and `pos` are always written (ASE needs them).
// - Column names: id -> id:I:1, species -> species + type_name, group -> group:S:1 (the name),
//   position -> pos:R:3, velocity -> velo:R:3 (ASE keeps it in Atoms.arrays["velo"], OVITO reads
//   it as Velocity), force -> forces:R:3 (ASE's calculator forces, Atoms.get_forces()),
//   kinetic_energy, potential_energy, speed -> :R:1 under their own names, virial ->
//   virial:R:3 (2D: xx yy xy) or virial:R:6 (3D: xx yy zz xy xz yz).
// - Names are written with whitespace replaced by '_' (atom lines split at whitespace).
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/io/appended_trajectory.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/io/part_file.hpp"
#include "macromd/io/trajectory_columns.hpp"

namespace macromd {

// The labels for the `species` column: `names` when every name is a chemical symbol spelled as
// ASE spells it, else "X" for each.
[[nodiscard]] std::vector<std::string> ase_species_labels(const std::vector<std::string>& names);

// The extended XYZ frame of a gathered frame; it must hold the species and position columns.
template <int D>
[[nodiscard]] XyzFrame to_xyz_frame(const TrajectoryFrame<D>& frame);

// The extended XYZ frame format of AppendedTrajectory (io/appended_trajectory.hpp).
struct ExtxyzFormat {
  [[nodiscard]] static std::vector<TrajectoryQuantity> required() {
    return {TrajectoryQuantity::kSpecies, TrajectoryQuantity::kPosition};
  }
  template <int D>
  static void append(PartFile& file, const TrajectoryFrame<D>& frame);
};

template <int D>
using ExtxyzTrajectory = AppendedTrajectory<D, ExtxyzFormat>;

}  // namespace macromd
