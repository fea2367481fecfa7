#pragma once
// Frames exported as LAMMPS data files, so that a user can continue a run in LAMMPS: format
// `lammps-data` of [[output.trajectory]]. Into one folder (default `lammps/`):
//
//   frame_000120.data   one atomic-style data file per frame (at least six digits of the step):
//                       box, Masses, `Atoms # atomic` (id type x y z 0 0 0), and Velocities
//                       when the `velocity` column is asked for (the whole-step v(n))
//   final.data          instead of the frame files with `final = true`: one file rewritten at
//                       every frame, so it holds the last frame written (the run's last step
//                       when the run completes)
//   in.settings         the pair style and coefficients, to `include` after read_data:
//                       pair_style lj/cut <largest cutoff>, one `pair_coeff i j eps sigma rc` per
//                       species pair (every pair explicit, mixed or not) and pair_modify shift
//                       yes: macromd's truncated and shifted LJ 12/6. Its comments give the
//                       commands that go before read_data (units lj, dimension, boundary,
//                       atom_style atomic) and what is not exported.
//
// Type = species index + 1; particles sorted by id; 2D systems have z in [-0.5, 0.5] and z = 0.
// Numbers are written with 17 significant digits (io/lammps_data.hpp), so read_data gets every
// bit back. Every file is written to `name.tmp` and renamed.
// What LAMMPS does not get from these files: bonds (springs), gravity, drag, the motion of tools
// and fixed groups, and the LJ exclusion of bonded pairs; reflecting faces are listed in
// in.settings as the `fix wall/reflect` that reproduces them.
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/core/species.hpp"
#include "macromd/io/lammps_data.hpp"
#include "macromd/io/trajectory_columns.hpp"
#include "macromd/observe/observer.hpp"

namespace macromd {

// The data file of a gathered frame (id, species and position columns needed; velocities
// included when the frame has them).
template <int D>
[[nodiscard]] LammpsData to_lammps_data(const TrajectoryFrame<D>& frame);

// The text of in.settings for `pairs` in `box` (boundary codes and reflecting walls).
template <int D>
[[nodiscard]] std::string lammps_settings(const PairTable& pairs, const Box<D>& box);

// The file name of the frame at `step`: frame_000120.data (at least six digits).
[[nodiscard]] std::string lammps_data_frame_name(std::int64_t step);

template <int D>
class LammpsDataTrajectory final : public Observer<D> {
 public:
  // Writes into `folder` (created if missing; throws RunError if it cannot be). Columns other
  // than id, species, position and velocity are refused by the factory, not here.
  LammpsDataTrajectory(std::int64_t interval, std::string folder, bool final_only,
                       const std::vector<TrajectoryQuantity>& columns);

  [[nodiscard]] bool needs_state() const override { return needs_state_; }
  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void write_state(StateWriter& out) const override { out.put<char>(settings_written_); }
  void read_state(StateReader& in, const System<D>& /*system*/) override {
    settings_written_ = in.get<char>() != 0;
  }

 private:
  std::vector<TrajectoryQuantity> quantities_;
  bool needs_state_;
  std::string folder_;
  bool final_only_;
  bool settings_written_ = false;
};

}  // namespace macromd
