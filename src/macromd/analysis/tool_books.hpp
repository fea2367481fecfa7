#pragma once
// The tools as a step operation: the books of every kinematic and fixed group (ToolLedger:
// force, work, travel, penetration), which observers read as StepInfo::tools, and the stage
// setting that holds kinematic groups still (a stage with tools_move = false). The tools' motion
// itself is their group's rule, applied by the integrator.
#include <vector>

#include "macromd/integrate/step_operation.hpp"
#include "macromd/observe/tool_ledger.hpp"

namespace macromd {

template <int D>
class ToolBooks final : public StepOperation<D> {
 public:
  // Per stage, whether the tools move; the first is in effect until a stage begins. Stages
  // beyond the list let them move.
  explicit ToolBooks(std::vector<char> moving_per_stage = {});

  [[nodiscard]] std::string_view name() const override { return "tools"; }
  [[nodiscard]] unsigned hooks() const override { return kAfterDrift | kAfterForce; }
  void start(System<D>& system, const StepContext<D>& context) override;
  void begin_stage(std::size_t stage, System<D>& system) override;
  // The step's prescribed velocities u(n) (the clock still reads t(n)).
  void after_drift(System<D>& system, const StepContext<D>& context) override;
  // Forces F(n+1) on the tools, the step's work and travel.
  void after_force(System<D>& system, const StepContext<D>& context) override;
  void publish(StepInfo<D>& info) const override;
  [[nodiscard]] std::string describe_stage(std::size_t stage) const override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

  [[nodiscard]] const ToolLedger<D>& ledger() const { return ledger_; }

 private:
  std::vector<char> moving_per_stage_;
  bool moving_ = true;
  ToolLedger<D> ledger_;
};

}  // namespace macromd
