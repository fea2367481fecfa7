#pragma once
// The progress display of a long run: step, percentage, simulated time, atom-steps per second
// and the time left. On a terminal it is one line redrawn a few times a second; otherwise (CI,
// pipes) a plain line every few seconds. It reads the clock, never the particles.
#include <chrono>
#include <cstdio>
#include <string>

#include "macromd/observe/observer.hpp"

namespace macromd {

template <int D>
class Progress final : public Observer<D> {
 public:
  // `total_steps` of the whole run (all stages), starting at `first_step`.
  Progress(std::FILE* out, bool terminal, std::int64_t first_step, std::int64_t total_steps);

  [[nodiscard]] bool needs_state() const override { return false; }
  [[nodiscard]] bool in_checkpoint() const override { return false; }
  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void finish(const System<D>& system) override;
  // Clears the live line (on a terminal) before other output is printed.
  void clear_line();

 private:
  void draw(const System<D>& system, bool final_line);

  std::FILE* out_;
  bool terminal_;
  std::int64_t first_step_, total_steps_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

// "1h 02m", "3m 07s", "12s".
[[nodiscard]] std::string format_duration(double seconds);

}  // namespace macromd
