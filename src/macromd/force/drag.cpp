#include "macromd/force/drag.hpp"

namespace macromd {

template <int D>
void Drag<D>::compute(System<D>& system, const NeighborList<D>& /*neighbors*/,
                      bool /*tally*/) const {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  const SelectionTable gamma = selection_table(selection_, system, [&](int) { return gamma_; });
  const int n_groups = gamma.n_groups;

  const int* __restrict species = p.species.data();
  const int* __restrict group = p.group.data();
  const double* __restrict c = gamma.values.data();
  for (int d = 0; d < D; ++d) {
    double* __restrict f = p.f[d].data();
    const double* __restrict v = p.v[d].data();  // v(n - 1/2)
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) f[i] -= c[species[i] * n_groups + group[i]] * v[i];
  }
}

template class Drag<2>;
template class Drag<3>;

}  // namespace macromd
