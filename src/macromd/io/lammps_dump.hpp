#pragma once
// LAMMPS text dump trajectory (`dump custom` layout), every frame appended to one file (default
// `trajectory.dump`), read by LAMMPS's own `read_dump`, MDAnalysis (format LAMMPSDUMP) and OVITO:
//
//   ITEM: TIMESTEP
//   20
//   ITEM: NUMBER OF ATOMS
//   60
//   ITEM: BOX BOUNDS pp ff pp
//   -2 8
//   1 9
//   -0.5 0.5
//   ITEM: ATOMS id type x y z vx vy vz
//   1 2 -1.25 3.5 0 0.01 -0.02 0
//
// - Exactly these nine header lines per frame and nothing else: MDAnalysis 2.4 finds frames by
//   counting n + 9 lines, and LAMMPS 2021 read_dump wants `ITEM: TIMESTEP` first. So there is no
//   `ITEM: TIME`; the simulated time is step x timestep (thermo.csv has both).
// - Particles sorted by id. `id`, `type` and `x y z` are always written (the readers need them);
//   type is the species index + 1 (LAMMPS types start at 1): type N is the N-th [[species]] of
//   the scenario. Species names are not in the file: a string column would stop readers that
//   parse every column as a number.
// - Boundary codes: periodic `pp`, reflecting and open `ff` (fixed, non-periodic: LAMMPS removes
//   atoms that leave, as an open face does). 2D: z bounds -0.5 0.5 with `pp` (LAMMPS 2D needs a
//   periodic z), and z = vz = fz = 0.
// - Columns: velocity -> vx vy vz, force -> fx fy fz (the names read_dump and MDAnalysis map to
//   velocities and forces), group -> group (group index + 1, the N-th group), kinetic_energy,
//   potential_energy, speed under their own names, virial -> virial_xx virial_yy virial_xy (2D)
//   or virial_xx virial_yy virial_zz virial_xy virial_xz virial_yz (3D), in energy units.
// - Reals as the shortest text that reads back to the same double (not LAMMPS's default %g), so
//   that a frame read with read_dump restarts from the exact state.
// - Particles lost through open faces change the atom count between frames: LAMMPS and OVITO
//   follow, MDAnalysis refuses such a file.
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/io/appended_trajectory.hpp"
#include "macromd/io/part_file.hpp"
#include "macromd/io/trajectory_columns.hpp"

namespace macromd {

// One frame of the dump as text; `frame` must hold the id, species and position columns.
template <int D>
[[nodiscard]] std::string format_lammps_dump_frame(const TrajectoryFrame<D>& frame);

// The dump frame format of AppendedTrajectory (io/appended_trajectory.hpp).
struct LammpsDumpFormat {
  [[nodiscard]] static std::vector<TrajectoryQuantity> required() {
    return {TrajectoryQuantity::kId, TrajectoryQuantity::kSpecies, TrajectoryQuantity::kPosition};
  }
  template <int D>
  static void append(PartFile& file, const TrajectoryFrame<D>& frame) {
    file.append(format_lammps_dump_frame(frame));
  }
};

template <int D>
using LammpsDumpTrajectory = AppendedTrajectory<D, LammpsDumpFormat>;

}  // namespace macromd
