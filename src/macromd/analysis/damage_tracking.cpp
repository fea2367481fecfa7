#include "macromd/analysis/damage_tracking.hpp"

#include "macromd/observe/observer.hpp"

namespace macromd {

template <int D>
void DamageTracking<D>::end_of_step(System<D>& system, const StepContext<D>& context) {
  if (context.observed) tracker_.update(system);
}

template <int D>
void DamageTracking<D>::publish(StepInfo<D>& info) const {
  info.damage = &tracker_;
}

template class DamageTracking<2>;
template class DamageTracking<3>;

}  // namespace macromd
