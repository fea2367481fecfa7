#include <algorithm>

#include "macromd/force/force_term.hpp"

namespace macromd {

template <int D>
void ForceField<D>::compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const {
  auto& p = system.particles;
  p.resize_owned_columns();
  for (auto& c : p.f) std::fill(c.begin(), c.end(), 0.0);
  if (tally) {
    std::fill(p.pe.begin(), p.pe.end(), 0.0);
    for (auto& c : p.virial) std::fill(c.begin(), c.end(), 0.0);
  }
  for (const auto& term : terms_) term->compute(system, neighbors, tally);
}

template class ForceField<2>;
template class ForceField<3>;

}  // namespace macromd
