#include "macromd/analysis/tool_books.hpp"

#include "macromd/observe/observer.hpp"

namespace macromd {

template <int D>
ToolBooks<D>::ToolBooks(std::vector<char> moving_per_stage)
    : moving_per_stage_(std::move(moving_per_stage)) {
  if (!moving_per_stage_.empty()) moving_ = moving_per_stage_.front() != 0;
}

template <int D>
void ToolBooks<D>::start(System<D>& system, const StepContext<D>& context) {
  ledger_.open(system);
  ledger_.start(system, *context.ranks);
}

template <int D>
void ToolBooks<D>::begin_stage(std::size_t stage, System<D>& system) {
  moving_ = stage >= moving_per_stage_.size() || moving_per_stage_[stage] != 0;
  for (Group<D>& g : system.groups) g.moving = moving_;
}

template <int D>
void ToolBooks<D>::after_drift(System<D>& system, const StepContext<D>& /*context*/) {
  if (!ledger_.empty()) ledger_.before_step(system);
}

template <int D>
void ToolBooks<D>::after_force(System<D>& system, const StepContext<D>& context) {
  if (!ledger_.empty()) ledger_.after_forces(system, context.dt, *context.ranks);
}

template <int D>
void ToolBooks<D>::publish(StepInfo<D>& info) const {
  info.tools = &ledger_;
}

template <int D>
std::string ToolBooks<D>::describe_stage(std::size_t stage) const {
  const bool moving = stage >= moving_per_stage_.size() || moving_per_stage_[stage] != 0;
  return moving ? std::string() : std::string(", tools held");
}

template <int D>
void ToolBooks<D>::write_state(StateWriter& out) const {
  out.tag("tools");
  out.put(moving_);
  ledger_.write_state(out);
}

template <int D>
void ToolBooks<D>::read_state(StateReader& in) {
  in.expect("tools");
  moving_ = in.get<bool>();
  ledger_.read_state(in);
}

template class ToolBooks<2>;
template class ToolBooks<3>;

}  // namespace macromd
