#pragma once
// Damage tracking as a step operation: at the end of every step an observer is due at, the
// contacts are found and coordination, damage and fragments updated (DamageTracker), which
// observers read as StepInfo::damage.
#include "macromd/integrate/step_operation.hpp"
#include "macromd/observe/damage.hpp"

namespace macromd {

template <int D>
class DamageTracking final : public StepOperation<D> {
 public:
  // Contacts closer than `factor` pair sigma; `fragments`: also count fragments.
  DamageTracking(double factor, bool fragments) : tracker_(factor, fragments) {}

  [[nodiscard]] std::string_view name() const override { return "damage"; }
  [[nodiscard]] unsigned hooks() const override { return kEndOfStep; }
  [[nodiscard]] bool analyses_whole_system() const override { return true; }
  void end_of_step(System<D>& system, const StepContext<D>& context) override;
  void publish(StepInfo<D>& info) const override;
  void write_state(StateWriter& out) const override { tracker_.write_state(out); }
  void read_state(StateReader& in) override { tracker_.read_state(in); }

  [[nodiscard]] const DamageTracker<D>& tracker() const { return tracker_; }

 private:
  DamageTracker<D> tracker_;
};

}  // namespace macromd
