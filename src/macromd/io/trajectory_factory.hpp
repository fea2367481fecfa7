#pragma once
// Trajectory writers from a scenario's [[output.trajectory]] spec: the one place that maps a
// format name to its observer.
//
//   format       file (relative to the run directory)          writer (header in io/)
//   extxyz       trajectory.extxyz                              ExtxyzTrajectory (extxyz_...)
//   lammps-dump  trajectory.dump                                LammpsDumpTrajectory (lammps_dump)
//   vtu          trajectory.pvd + trajectory/frame_<step>.vtu   VtuTrajectory (vtu_writer)
//   h5md         trajectory.h5                                  H5mdTrajectory (h5md_trajectory)
//   lammps-data  lammps/frame_<step>.data, lammps/in.settings   LammpsDataTrajectory (lammps_...)
//
// Options (spec.options, values as TOML text): `file`, a string, replaces the default file name;
// it must be a relative path inside the run directory. For vtu it names the .pvd, which must end
// in ".pvd", and the frames go to the folder of the same name without it ("run.pvd" -> "run/");
// for lammps-data it names the folder. h5md: `compression`, an integer 0 ... 9 (deflate level).
// lammps-data: `final`, a boolean (one final.data instead of a file per frame).
#include <memory>
#include <string>
#include <vector>

#include "macromd/observe/observer.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// The trajectory's file relative to the run directory (for vtu, the .pvd). Throws InputError at
// the offending key of spec.origin on an unknown format, an unknown or bad option, a bad `file`,
// or (lammps-data) a column the format cannot hold.
[[nodiscard]] std::string trajectory_file(const OutputSpec& spec);
// The formats the factory writes, in its table's order (the schema's choices must be these).
[[nodiscard]] std::vector<std::string> trajectory_format_names();

// The writer of `spec`, writing into `run_dir` (which must exist; subfolders the files need are
// created). Throws InputError at spec.origin (format, columns, every, options) for a spec that
// cannot be written, and RunError if a file or folder cannot be created. The caller sets the
// final step (Observer::set_final_step) if the last step must be written whatever the interval.
template <int D>
[[nodiscard]] std::unique_ptr<Observer<D>> make_trajectory_writer(const OutputSpec& spec,
                                                                  const std::string& run_dir);

}  // namespace macromd
