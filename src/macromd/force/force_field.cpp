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
  if (!tally || !term_energies_) {
    for (const auto& term : terms_) term->compute(system, neighbors, tally);
    return;
  }
  // The running sum of pe in index order after each term: its differences are the terms'
  // energies, which then add up to the same serial sum the thermo takes.
  const auto pe_sum = [&p] {
    double sum = 0.0;
    for (std::size_t i = 0; i < p.n_local(); ++i) sum += p.pe[i];
    return sum;
  };
  term_energies_->clear();
  double before = 0.0;
  for (const auto& term : terms_) {
    term->compute(system, neighbors, true);
    const double after = pe_sum();
    term_energies_->push_back({term->name(), after - before});
    before = after;
  }
}

template class ForceField<2>;
template class ForceField<3>;

}  // namespace macromd
