#pragma once
// H5MD trajectory (HDF5, the H5MD 1.1 layout, https://www.nongnu.org/h5md/h5md.html) for large
// runs: binary, chunked, optionally compressed; read by h5py, MDAnalysis (3D only) and OVITO.
// Default file `trajectory.h5`:
//
//   /h5md                     attribute version = [1, 1]
//     author                  attribute name (the USER, else "unknown")
//     creator                 attributes name = "macromd", version
//   /particles/all
//     box                     attributes dimension (D), boundary (D strings: "periodic" or
//                             "none"); edges: time-dependent group (step, time, value
//                             [frames, D, D]), the edge vectors as rows of a diagonal matrix
//                             (MDAnalysis reads only a time-dependent matrix)
//     position                step [frames] int64, time [frames] float64, value [frames, N, D]
//     id                      time-dependent: value [frames, N] int64, -1 in a slot whose
//                             particle was lost
//     species                 time-independent [N] int32: the species index
//     mass                    time-independent [N] float64
//     group                   time-independent [N] int32, when the `group` column is asked for
//     velocity, force         time-dependent, value [frames, N, D]
//     kinetic_energy, potential_energy, speed   time-dependent, value [frames, N]
//     virial                  time-dependent, value [frames, N, 3 (2D: xx yy xy) or 6 (3D: xx yy
//                             zz xy xz yz)]
//   /parameters/macromd       attributes box_lo (D reals: positions are absolute, the box is
//                             [box_lo, box_lo + edges)), species_names, group_names
//
// Slots: N and the order are those of the first frame (particles sorted by id); slot k holds
// the same particle in every frame. A particle lost through an open face leaves its slot with
// id -1 and NaN reals (H5MD's fill values for a varying particle number). A particle that was
// not in the first frame is a RunError.
// value datasets are extendible along time and chunked one frame deep and ~1 MiB wide;
// `compression` > 0 adds HDF5's shuffle and deflate (gzip) at that level.
//
// The same step observed twice (a stage of zero steps) overwrites its frame: one frame per step.
// HDF5's object modification times are switched off, so that the same run writes the same bytes.
// The file is written as `path.part`, flushed after each frame, and renamed to `path` by
// finish(): an HDF5 file is only complete once closed, so a file under the final name is always
// whole, and a run that stops early leaves `path.part`.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "macromd/io/trajectory_columns.hpp"
#include "macromd/observe/observer.hpp"

namespace macromd {

class H5mdFile;  // the HDF5 handles (h5md_file.cpp), kept out of this header

template <int D>
class H5mdTrajectory final : public Observer<D> {
 public:
  // Creates `path.part` at once (throws RunError naming it if it cannot). `compression` is a
  // deflate level 0 ... 9 (0: none).
  H5mdTrajectory(std::int64_t interval, std::string path,
                 const std::vector<TrajectoryQuantity>& columns, int compression);
  ~H5mdTrajectory() override;

  [[nodiscard]] bool needs_state() const override { return needs_state_; }
  // Appends a frame; throws RunError naming the file if it cannot be written (and every later
  // frame throws too; finish() then leaves `path.part`).
  void observe(const System<D>& system, const StepInfo<D>& info) override;
  // Closes the file and renames it to `path`; throws RunError naming it if that fails.
  void finish(const System<D>& system) override;

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string part_path() const { return path_ + ".part"; }

  // The frame count and the first frame's ids: a resumed run reopens the file, cuts its
  // series back to that count and appends on.
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in, const System<D>& system) override;

 private:
  void first_frame(const TrajectoryFrame<D>& frame);

  std::vector<TrajectoryQuantity> quantities_;
  bool needs_state_;
  std::string path_;
  int compression_;
  std::unique_ptr<H5mdFile> file_;
  std::vector<std::int64_t> slot_ids_;  // the first frame's ids, ascending
  std::vector<std::size_t> slot_of_;    // per particle of the current frame: its slot
  std::int64_t frames_ = 0;
  std::int64_t last_step_ = -1;
};

}  // namespace macromd
