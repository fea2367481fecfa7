#pragma once
// The frames of a run's trajectory for the viewer, read through io/'s readers, and followed while
// the run still writes them:
//   extxyz       trajectory.extxyz (or .part while running): indexed by byte offset, new frames
//                found by scanning only what was appended; one frame parsed on demand
//                (read_extxyz_text); an incomplete last frame is not listed until it is whole
//   lammps-dump  trajectory.dump (or .part): read whole with read_lammps_dump when the file
//                changed, the .part cut at its last complete frame first
//   vtu          trajectory.pvd: the listed .vtu files, each read on demand (read_vtu)
//   h5md         trajectory.h5 (io/h5md_reader): re-indexed when it changes, one frame read on
//                demand. Only a closed file can be read: a live run holds a lock on its .part
//                (macromd does not write HDF5's single-writer/multiple-reader mode), and the
//                page says so; a killed run's .part is read as far as HDF5 can.
// A text or VTU trajectory is preferred to an H5MD one when the run wrote both.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "macromd/app/view/view_frame.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd::view {

struct FrameEntry {
  std::int64_t step = 0;
  double time = 0.0;
};

class TrajectorySource {
 public:
  virtual ~TrajectorySource() = default;
  // Looks for frames written since the last call; the list only grows.
  virtual void refresh() = 0;
  [[nodiscard]] virtual const std::vector<FrameEntry>& frames() const = 0;
  // Frame k of frames(); InputError (file:line) when its text is corrupt.
  [[nodiscard]] virtual ViewFrame read(std::size_t k) = 0;
  [[nodiscard]] virtual std::string format() const = 0;
  [[nodiscard]] virtual std::string file() const = 0;  // relative to the run directory
};

// The source of the run's first extxyz, lammps-dump or vtu trajectory, else its first h5md one,
// or nullptr when it wrote none (`why` says so).
[[nodiscard]] std::unique_ptr<TrajectorySource> open_trajectory(const std::filesystem::path& run,
                                                                const Scenario& scenario,
                                                                std::string& why);

}  // namespace macromd::view
