#pragma once
// The one pair loop: for each owned particle i, sum the potential's force over its full
// neighbour row. Each particle's force is summed by one thread in the row's fixed order, so the
// result does not depend on the number of threads. Energy and virial tallies, and the lookup of
// per-species-pair parameters, are compile-time switches of the same loop body.
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "macromd/force/force_term.hpp"
#include "macromd/force/pair_term.hpp"

namespace macromd {

template <int D, class Potential>
class PairForce final : public ForceTerm<D> {
 public:
  using Pair = typename Potential::Pair;

  explicit PairForce(const PairTable& table) : n_species_(table.size()) {
    params_.reserve(static_cast<std::size_t>(n_species_) * n_species_);
    for (int a = 0; a < n_species_; ++a)
      for (int b = 0; b < n_species_; ++b) params_.push_back(Potential::prepare(table(a, b)));
  }
  // Prepared coefficients of every species pair (a, b) at a * n_species + b, which is how
  // force/make_pair_force.cpp gives a pair without interaction a zeroed Pair (rc2 = 0).
  PairForce(int n_species, std::vector<Pair> params)
      : n_species_(n_species), params_(std::move(params)) {}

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
  // kLanes particles of one block per SIMD vector: lane k reads particle k's m-th neighbour
  // (see neighbor/neighbor_table.hpp). Padded entries (m beyond the lane's count) are valid
  // indices whose terms are masked to zero, exactly as a pair beyond the cutoff.
  template <bool kTally, bool kMixed>
  void loop(System<D>& system, const NeighborList<D>& neighbors) const {
    constexpr int kSym = kSymComponents<D>;
    auto& p = system.particles;
    const std::size_t n = p.n_local();
    const NeighborTable& table = neighbors.table();
    const std::size_t n_blocks = table.blocks();
    const std::uint32_t* __restrict counts = table.counts();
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
    std::array<double*, kSym> vir;
    for (int c = 0; c < kSym; ++c) vir[c] = p.virial[c].data();

#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < n_blocks; ++b) {
      const RowBlock& block = table.block(b);
      if (block.wide)
        block_sum<kTally, kMixed>(b, table.wide_rows(b), 0u, block.length, n, counts, species,
                                  params, ns, x, f, pe, vir);
      else
        block_sum<kTally, kMixed>(b, table.compact_rows(b), block.base, block.length, n, counts,
                                  species, params, ns, x, f, pe, vir);
    }
  }

  // One block: its rows are 16-bit offsets from `base` or 32-bit indices (Index), the same sum.
  template <bool kTally, bool kMixed, typename Index>
  static void block_sum(std::size_t b, const Index* __restrict rows, std::uint32_t base,
                        std::uint32_t length, std::size_t n, const std::uint32_t* __restrict counts,
                        const int* __restrict species,
                        const typename Potential::Pair* __restrict params, int ns,
                        std::array<const double*, D> x, std::array<double*, D> f,
                        double* __restrict pe, std::array<double*, kSymComponents<D>> vir) {
    constexpr int kSym = kSymComponents<D>;
    const std::size_t first = b * kLanes;
    const std::size_t lanes = std::min(kLanes, n - first);
    alignas(64) double xi[D][kLanes];
    alignas(64) double fi[D][kLanes] = {};
    alignas(64) double energy[kLanes] = {};
    alignas(64) double w[kSym][kLanes] = {};
    alignas(64) int si[kLanes] = {};
    alignas(
        64) double count[kLanes] = {};  // as doubles: the lane mask stays in the doubles' vectors
    for (std::size_t k = 0; k < kLanes; ++k) {
      for (int d = 0; d < D; ++d) xi[d][k] = k < lanes ? x[d][first + k] : 0.0;
      if constexpr (kMixed) si[k] = k < lanes ? species[first + k] * ns : 0;
      count[k] = k < lanes ? static_cast<double>(counts[first + k]) : 0.0;
    }
    for (std::uint32_t m = 0; m < length; ++m) {
      // The row's indices widened first, so that the vectorised loop sees 32-bit indices only.
      const Index* __restrict js = rows + m * kLanes;
      alignas(32) std::uint32_t jm[kLanes];
#pragma omp simd aligned(jm : 32)
      for (std::size_t k = 0; k < kLanes; ++k) jm[k] = base + js[k];
      const double mm = static_cast<double>(m);
#pragma omp simd
      for (std::size_t k = 0; k < kLanes; ++k) {
        const std::uint32_t j = jm[k];
        double dx[D], r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          dx[d] = xi[d][k] - x[d][j];
          r2 += dx[d] * dx[d];
        }
        const auto& pp = kMixed ? params[si[k] + species[j]] : params[0];
        const bool inside = (r2 < pp.rc2) & (mm < count[k]);
        const PairTerm t = Potential::evaluate(r2, pp);
        const double fr = inside ? t.force_over_r : 0.0;
        for (int d = 0; d < D; ++d) fi[d][k] += fr * dx[d];
        if constexpr (kTally) {
          energy[k] += inside ? t.energy : 0.0;
          int c = 0;
          for (int a = 0; a < D; ++a) w[c++][k] += dx[a] * dx[a] * fr;
          for (int a = 0; a < D; ++a)
            for (int e = a + 1; e < D; ++e) w[c++][k] += dx[a] * dx[e] * fr;
        }
      }
    }
    for (std::size_t k = 0; k < lanes; ++k) {
      const std::size_t i = first + k;
      for (int d = 0; d < D; ++d) f[d][i] += fi[d][k];
      if constexpr (kTally) {
        // Each pair appears in both partners' rows: half of its energy and virial to each.
        pe[i] += 0.5 * energy[k];
        for (int c = 0; c < kSym; ++c) vir[c][i] += 0.5 * w[c][k];
      }
    }
  }

  int n_species_;
  std::vector<typename Potential::Pair> params_;
};

}  // namespace macromd
