#pragma once
// The cell-averaged field output (`[[output.field]]`, docs/fields.md): a grid of cells tiling
// the box, sampled every `every` steps; `samples` snapshots make one window, which goes to the
// sinks (CSV, VTI, PNG) and starts afresh; windows are aligned to the step count
// (analysis/window_clock.hpp). Each particle counts in the cell holding its position.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "macromd/analysis/field_accumulator.hpp"
#include "macromd/analysis/window_clock.hpp"
#include "macromd/observe/field_sink.hpp"
#include "macromd/observe/observer.hpp"

namespace macromd {

struct FieldAveragerSettings {
  std::int64_t every = 1;         // steps between snapshots
  std::int64_t samples = 1;       // snapshots per window
  std::int64_t min_samples = 1;   // particle-samples a cell needs to be valid
  std::vector<double> cell_size;  // requested, per axis (the grid rounds it to tile the box)
  FieldSelection fields;
  std::vector<std::string> outline;  // bodies outlined on the maps (tools always are)
};

template <int D>
class FieldAverager final : public Observer<D> {
 public:
  FieldAverager(FieldAveragerSettings settings, std::vector<std::unique_ptr<FieldSink>> sinks);

  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void finish(const System<D>& system) override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in, const System<D>& system) override;

  [[nodiscard]] const std::optional<FieldWindow>& last_window() const { return last_; }
  [[nodiscard]] std::int64_t windows_written() const { return written_; }

 private:
  // The grid over the box and the sums over it, made at the first snapshot.
  void make_grid(const System<D>& system);
  FieldAveragerSettings settings_;
  std::vector<std::unique_ptr<FieldSink>> sinks_;
  std::optional<FieldGrid> grid_;  // built from the box at the first snapshot
  std::optional<FieldAccumulator<D>> sums_;
  std::vector<std::string> species_;
  std::int64_t window_ = -1;  // index of the window being summed
  std::optional<FieldWindow> last_;
  std::int64_t written_ = 0;
};

}  // namespace macromd
