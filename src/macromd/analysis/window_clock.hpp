#pragma once
// The averaging windows of field, profile and probe outputs: a snapshot every `every` steps,
// `samples` snapshots a window. Windows are aligned to the step count: the window ending at step
// s (a multiple of every * samples) holds the snapshots at the multiples of `every` in
// (s - every * samples, s]; it is complete only with all of them, so that a run starting or
// stopping inside a window never writes a partial average.
#include <cstdint>

namespace macromd {

struct WindowClock {
  std::int64_t every = 1;
  std::int64_t samples = 1;

  // Whether a snapshot is taken at `step` (not the run's final step when off the grid).
  [[nodiscard]] bool samples_at(std::int64_t step) const { return step % every == 0; }
  // Index of the window a snapshot at `step` (>= 0) belongs to.
  [[nodiscard]] std::int64_t window_of(std::int64_t step) const {
    const std::int64_t span = every * samples;
    return (step + span - 1) / span;
  }
  // Whether a window with `snapshots` snapshots ends complete at `step`.
  [[nodiscard]] bool completes(std::int64_t step, std::int64_t snapshots) const {
    return step % (every * samples) == 0 && snapshots == samples;
  }
};

}  // namespace macromd
