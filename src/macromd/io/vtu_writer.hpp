#pragma once
// VTK trajectory for ParaView and VisIt: one VTK XML UnstructuredGrid file per frame
// (`trajectory/frame_000120.vtu`, named by step) plus a ParaView collection `trajectory.pvd` that
// lists every frame with its simulated time.
//
// A .vtu file (VTK file format version 1.0, header_type UInt64, byte order of this machine):
//   <FieldData>  TimeValue (Float64, what ParaView shows as time), step (Int64), box_lo, box_hi
//                (Float64 x 3; 2D: z = 0), periodic (Int32 x 3, 1 = periodic; 2D: z = 0),
//                species_names, group_names (String arrays, by index)
//   <Piece NumberOfPoints=n NumberOfCells=n>
//     <Points>     Float64 x 3, absolute positions, z = 0 in 2D
//     <Cells>      one VTK_VERTEX (type 1) per particle, so that every filter sees the particles
//     <PointData>  one array per trajectory column other than position, particles sorted by id:
//                  id Int64; species, group Int32 (index into the name arrays); velocity, force
//                  Float64 x 3 (z = 0 in 2D); kinetic_energy, potential_energy, speed Float64;
//                  virial Float64 x 3 (2D: xx yy xy) or x 6 in VTK's symmetric-tensor order
//                  (xx yy zz xy yz xz, so ParaView's tensor filters read it right), with
//                  ComponentName attributes naming each component.
// Numeric arrays are raw binary in <AppendedData encoding="raw">: each block is a UInt64 byte
// count followed by the values, `offset` counting from the byte after the '_' marker. String
// arrays are inline ASCII (VTK's form: character codes, each string ended by 0).
//
// Each frame is written to `frame_*.vtu.tmp` and renamed; after each frame the .pvd is rewritten
// the same way (and once more by finish()), so that a run that stops early still leaves a
// readable series of its complete frames.
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/io/trajectory_columns.hpp"
#include "macromd/observe/observer.hpp"

namespace macromd {

// One .vtu file; `frame` must hold the position column.
template <int D>
[[nodiscard]] std::string format_vtu(const TrajectoryFrame<D>& frame);

struct PvdEntry {
  double time = 0.0;
  std::int64_t step = 0;
  std::string file;  // relative to the .pvd file's folder
};

// The entries of a collection as a checkpoint keeps them.
void write_pvd_entries(StateWriter& out, const std::vector<PvdEntry>& entries);
[[nodiscard]] std::vector<PvdEntry> read_pvd_entries(StateReader& in);

// A ParaView collection (`<VTKFile type="Collection">`) of `entries`, in their order.
[[nodiscard]] std::string format_pvd(const std::vector<PvdEntry>& entries);

// The file name of the frame at `step`: frame_000120.vtu (at least six digits).
[[nodiscard]] std::string vtu_frame_name(std::int64_t step);

template <int D>
class VtuTrajectory final : public Observer<D> {
 public:
  // Frames go to `frame_dir` (created if missing; throws RunError if it cannot be), which
  // `frame_dir_in_pvd` names relative to the folder of `pvd_path`.
  VtuTrajectory(std::int64_t interval, std::string pvd_path, std::string frame_dir,
                std::string frame_dir_in_pvd, const std::vector<TrajectoryQuantity>& columns);

  [[nodiscard]] bool needs_state() const override { return needs_state_; }
  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void write_state(StateWriter& out) const override { write_pvd_entries(out, entries_); }
  void read_state(StateReader& in, const System<D>& /*system*/) override {
    entries_ = read_pvd_entries(in);
  }
  void finish(const System<D>& system) override;

  [[nodiscard]] const std::string& pvd_path() const { return pvd_path_; }
  [[nodiscard]] const std::vector<PvdEntry>& frames() const { return entries_; }

 private:
  std::vector<TrajectoryQuantity> quantities_;
  bool needs_state_;
  std::string pvd_path_;
  std::string frame_dir_;
  std::string frame_dir_in_pvd_;
  std::vector<PvdEntry> entries_;
};

}  // namespace macromd
