#pragma once
// Reads back the H5MD trajectories macromd writes (io/h5md_trajectory.hpp, docs/file-formats.md):
// the frames' steps and times, the time-independent species and groups, and one frame's
// particles on demand. Only macromd's own layout (particles/all with position, id, species, the
// box, parameters/macromd) is read; every other time series under particles/all (velocity,
// force, potential_energy, ...) comes back as a named column. Slots of particles lost before a
// frame have id -1 and NaN values there (as written).
//
// A file that HDF5 cannot open or whose layout is not macromd's is an InputError naming it. A
// file still being written (trajectory.h5.part of a live run) is normally locked by its writer:
// opening it fails with HDF5's "unable to lock file", which the message says.
#include <cstdint>
#include <string>
#include <vector>

namespace macromd {

struct H5mdColumn {
  std::string name;
  int width = 1;               // components per particle
  std::vector<double> values;  // slots x width
};

struct H5mdFrame {
  std::int64_t step = 0;
  double time = 0.0;
  std::vector<std::int64_t> id;     // per slot; -1 for a particle lost before this frame
  std::vector<double> position;     // slots x dimension
  std::vector<double> edges;        // the box lengths along each axis
  std::vector<H5mdColumn> columns;  // every other time-dependent element
};

class H5mdReader {
 public:
  // Opens `path` and reads its index (steps, times, species, groups, names).
  explicit H5mdReader(std::string path);

  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] int dimension() const noexcept { return dimension_; }
  [[nodiscard]] std::size_t slots() const noexcept { return slots_; }
  [[nodiscard]] const std::vector<std::int64_t>& steps() const noexcept { return steps_; }
  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }
  [[nodiscard]] const std::vector<double>& box_lo() const noexcept { return box_lo_; }
  // Per slot: index into species_names(), and into group_names() (empty without groups).
  [[nodiscard]] const std::vector<std::int32_t>& species() const noexcept { return species_; }
  [[nodiscard]] const std::vector<std::int32_t>& groups() const noexcept { return groups_; }
  [[nodiscard]] const std::vector<std::string>& species_names() const noexcept {
    return species_names_;
  }
  [[nodiscard]] const std::vector<std::string>& group_names() const noexcept {
    return group_names_;
  }
  // Frame k (< steps().size()), read from the file now.
  [[nodiscard]] H5mdFrame read(std::size_t k) const;

 private:
  std::string path_;
  int dimension_ = 0;
  std::size_t slots_ = 0;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_;
  std::vector<double> box_lo_;
  std::vector<std::int32_t> species_, groups_;
  std::vector<std::string> species_names_, group_names_;
  std::vector<std::string> series_;  // the other time-dependent elements under particles/all
};

}  // namespace macromd
