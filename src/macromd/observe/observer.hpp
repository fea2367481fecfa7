#pragma once
// Observers look at the system at whole steps on their own interval: thermo log, trajectory
// writers, field averagers, renderers, checkpoints. They read; they never change a particle.
#include <array>
#include <cstdint>
#include <vector>

#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"
#include "macromd/observe/damage.hpp"
#include "macromd/observe/tool_ledger.hpp"

namespace macromd {

template <int D>
struct StepInfo {
  double dt = 0.0;
  // Whole-step velocities of the owned particles (the state itself carries half-step ones).
  const std::array<std::vector<double>, D>* velocity = nullptr;
  std::int64_t neighbor_rebuilds = 0;
  std::int64_t last_step = 0;            // the step the current run will end on
  const ToolLedger<D>* tools = nullptr;  // force, work and travel of tools and fixed groups
  // Coordination, damage and fragments at this step, when the run tracks them (else null).
  const DamageTracker<D>* damage = nullptr;
};

template <int D>
class Observer {
 public:
  explicit Observer(std::int64_t interval) : interval_(interval) {}
  virtual ~Observer() = default;

  // Due at every multiple of the interval (0: never) and at the final step, if one is set.
  [[nodiscard]] bool due(std::int64_t step) const {
    return (interval_ > 0 && step % interval_ == 0) || step == final_step_;
  }
  [[nodiscard]] std::int64_t interval() const { return interval_; }
  // Makes the last step of the whole run due too, whatever the interval.
  void set_final_step(std::int64_t step) { final_step_ = step; }

  // Whether observe() reads energies, virials or velocities; if not (a progress display), a due
  // step costs no tally.
  [[nodiscard]] virtual bool needs_state() const { return true; }
  // Called on due steps; when needs_state(), per-particle energies and virials are tallied and
  // info.velocity holds whole-step velocities.
  virtual void observe(const System<D>& system, const StepInfo<D>& info) = 0;
  // Called once when the run is over (or stops on an error): complete and rename files.
  virtual void finish(const System<D>&) {}

  // What a checkpoint keeps of the observer, so that a resumed run writes the rest of its
  // files as the uninterrupted run would (frame lists, partial averages, whether a header is
  // written). The files themselves are cut back to the checkpoint by the resume
  // (io/output_files.hpp) and opened to append (io/output_start.hpp). An observer that keeps
  // nothing across steps writes nothing; one that writes no file either (a progress display,
  // which a resumed run may show or not) is left out of checkpoints.
  [[nodiscard]] virtual bool in_checkpoint() const { return true; }
  virtual void write_state(StateWriter& /*out*/) const {}
  // `system` is the restored one (what a lazily made grid is made from).
  virtual void read_state(StateReader& /*in*/, const System<D>& /*system*/) {}

 private:
  std::int64_t interval_;
  std::int64_t final_step_ = -1;
};

}  // namespace macromd
