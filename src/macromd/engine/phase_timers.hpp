#pragma once
// Wall-clock seconds spent in each phase of the step, summed over the run (steady_clock; a few
// clock reads per step, far below the cost of any phase).
#include <array>
#include <chrono>
#include <string_view>

namespace macromd {

enum class Phase { kIntegrate, kOperations, kDomain, kHalo, kNeighbor, kForce, kObservers };
inline constexpr int kPhaseCount = 7;
// Names as in manifest.json's "timings" and the table `macromd run` prints.
inline constexpr std::array<std::string_view, kPhaseCount> kPhaseName = {
    "integrate", "operations", "domain", "halo", "neighbor", "force", "observers"};

class PhaseTimers {
 public:
  using Clock = std::chrono::steady_clock;

  // Adds the time from its making to its end to one phase.
  class Scope {
   public:
    Scope(PhaseTimers& timers, Phase phase)
        : timers_(timers), phase_(phase), start_(Clock::now()) {}
    ~Scope() { timers_.seconds_[static_cast<int>(phase_)] += seconds_since(start_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimers& timers_;
    Phase phase_;
    Clock::time_point start_;
  };

  [[nodiscard]] Scope time(Phase phase) { return Scope(*this, phase); }
  [[nodiscard]] double seconds(Phase phase) const { return seconds_[static_cast<int>(phase)]; }
  [[nodiscard]] double total() const {
    double sum = 0.0;
    for (const double s : seconds_) sum += s;
    return sum;
  }

 private:
  static double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }
  std::array<double, kPhaseCount> seconds_{};
};

}  // namespace macromd
