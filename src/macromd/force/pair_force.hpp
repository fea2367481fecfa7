#pragma once
// The one pair loop: for each owned particle i, sum the potential's force over its full
// neighbour row. Each particle's force is summed by one thread in the row's fixed order, so the
// result does not depend on the number of threads. Energy and virial tallies, and the lookup of
// per-species-pair parameters, are compile-time switches of the same loop body.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "macromd/force/force_term.hpp"

namespace macromd {

template <int D, class Potential>
class PairForce final : public ForceTerm<D> {
 public:
  explicit PairForce(const PairTable& table) : n_species_(table.size()) {
    params_.reserve(static_cast<std::size_t>(n_species_) * n_species_);
    for (int a = 0; a < n_species_; ++a)
      for (int b = 0; b < n_species_; ++b) params_.push_back(Potential::prepare(table(a, b)));
  }

  [[nodiscard]] std::string_view name() const override { return "pair"; }

  void compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const override {
    const bool mixed = n_species_ > 1;
    if (tally) {
      mixed ? loop<true, true>(system, neighbors) : loop<true, false>(system, neighbors);
    } else {
      mixed ? loop<false, true>(system, neighbors) : loop<false, false>(system, neighbors);
    }
  }

 private:
  template <bool kTally, bool kMixed>
  void loop(System<D>& system, const NeighborList<D>& neighbors) const {
    auto& p = system.particles;
    const std::size_t n = p.n_local();
    const std::uint32_t* __restrict table = neighbors.table();
    const std::uint32_t* __restrict counts = neighbors.counts();
    const std::size_t stride = neighbors.stride();
    const int* __restrict species = p.species.data();
    const typename Potential::Pair* __restrict params = params_.data();
    const int ns = n_species_;
    std::array<const double*, D> x;
    std::array<double*, D> f;
    for (int d = 0; d < D; ++d) {
      x[d] = p.x[d].data();
      f[d] = p.f[d].data();
    }
    double* __restrict pe = p.pe.data();
    std::array<double*, kSymComponents<D>> vir;
    for (int c = 0; c < kSymComponents<D>; ++c) vir[c] = p.virial[c].data();

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t* __restrict row = table + i * stride;
      const std::uint32_t count = counts[i];
      const typename Potential::Pair* __restrict row_params =
          kMixed ? params + static_cast<std::size_t>(species[i]) * ns : params;
      double xi[D], fi[D] = {};
      for (int d = 0; d < D; ++d) xi[d] = x[d][i];
      double energy = 0.0;
      double w[kSymComponents<D>] = {};
      for (std::uint32_t k = 0; k < count; ++k) {
        const std::uint32_t j = row[k];
        double dx[D], r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          dx[d] = xi[d] - x[d][j];
          r2 += dx[d] * dx[d];
        }
        const auto& pp = kMixed ? row_params[species[j]] : row_params[0];
        if (r2 >= pp.rc2) continue;
        const PairTerm t = Potential::evaluate(r2, pp);
        for (int d = 0; d < D; ++d) fi[d] += t.force_over_r * dx[d];
        if constexpr (kTally) {
          energy += t.energy;
          int c = 0;
          for (int a = 0; a < D; ++a) w[c++] += dx[a] * dx[a] * t.force_over_r;
          for (int a = 0; a < D; ++a)
            for (int b = a + 1; b < D; ++b) w[c++] += dx[a] * dx[b] * t.force_over_r;
        }
      }
      for (int d = 0; d < D; ++d) f[d][i] += fi[d];
      if constexpr (kTally) {
        // Each pair appears in both partners' rows: half of its energy and virial to each.
        pe[i] += 0.5 * energy;
        for (int c = 0; c < kSymComponents<D>; ++c) vir[c][i] += 0.5 * w[c];
      }
    }
  }

  int n_species_;
  std::vector<typename Potential::Pair> params_;
};

}  // namespace macromd
