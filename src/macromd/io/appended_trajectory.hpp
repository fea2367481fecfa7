#pragma once
// A trajectory whose frames are all appended to one file (extended XYZ, LAMMPS dump): the one
// observer behind every such format. The file is `path.part` while the run lasts and is renamed
// to `path` by finish() (io/part_file.hpp), so a file under its final name is always whole.
//
// The format is a policy type with two static members, so that adding an appended format is one
// formatter and one alias, and no virtual call is made per frame:
//
//   struct SomeFormat {
//     // Columns the format always writes, first and in this order (e.g. id, species, position).
//     static std::vector<TrajectoryQuantity> required();
//     // Appends one gathered frame to the file; throws RunError (through PartFile) on failure.
//     template <int D> static void append(PartFile& file, const TrajectoryFrame<D>& frame);
//   };
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "macromd/io/part_file.hpp"
#include "macromd/io/trajectory_columns.hpp"
#include "macromd/observe/observer.hpp"

namespace macromd {

template <int D, class Format>
class AppendedTrajectory final : public Observer<D> {
 public:
  // Creates `path.part` at once (throws RunError if it cannot), renamed to `path` by finish().
  // The frame holds Format::required() and then the other `columns`, in their order.
  AppendedTrajectory(std::int64_t interval, std::string path,
                     const std::vector<TrajectoryQuantity>& columns)
      : Observer<D>(interval),
        quantities_(with_required(Format::required(), columns)),
        needs_state_(macromd::needs_state(quantities_)),
        file_(std::move(path)) {}

  [[nodiscard]] bool needs_state() const override { return needs_state_; }
  void observe(const System<D>& system, const StepInfo<D>& info) override {
    Format::append(file_, gather_frame(system, info, quantities_));
  }
  void finish(const System<D>&) override { file_.complete(); }

  [[nodiscard]] const std::string& path() const { return file_.path(); }

 private:
  std::vector<TrajectoryQuantity> quantities_;
  bool needs_state_;
  PartFile file_;
};

}  // namespace macromd
