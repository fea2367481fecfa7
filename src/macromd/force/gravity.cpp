#include "macromd/force/gravity.hpp"

namespace macromd {

template <int D>
void Gravity<D>::compute(System<D>& system, const NeighborList<D>& /*neighbors*/,
                         bool tally) const {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  // m_s for the selected (species, group) pairs, 0 for the others.
  const SelectionTable mass =
      selection_table(selection_, system, [&](int s) { return system.pairs.mass(s); });
  const int n_groups = mass.n_groups;
  Vec<D> g_energy = g_;  // components that have a potential (non-periodic axes)
  for (int d = 0; d < D; ++d)
    if (system.box.periodic(d)) g_energy[d] = 0.0;

  const int* __restrict species = p.species.data();
  const int* __restrict group = p.group.data();
  const double* __restrict w = mass.values.data();
  for (int d = 0; d < D; ++d) {
    double* __restrict f = p.f[d].data();
    const double gd = g_[d];
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) f[i] += w[species[i] * n_groups + group[i]] * gd;
  }
  if (!tally) return;
  double* __restrict pe = p.pe.data();
  const Vec<D> lo = system.box.lo;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double g_dot_h = 0.0;
    for (int d = 0; d < D; ++d) g_dot_h += g_energy[d] * (p.x[d][i] - lo[d]);
    pe[i] -= w[species[i] * n_groups + group[i]] * g_dot_h;
  }
}

template class Gravity<2>;
template class Gravity<3>;

}  // namespace macromd
