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
#include "macromd/force/gather_lanes.hpp"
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

  // The per-lane sums of one block, kept in vector-shaped arrays across its rows.
  struct LaneSums {
    alignas(64) double xi[D][kLanes];
    alignas(64) double fi[D][kLanes] = {};
    alignas(64) double energy[kLanes] = {};
    alignas(64) double w[kSymComponents<D>][kLanes] = {};
    alignas(64) int si[kLanes] = {};
    // The lanes' neighbour counts as doubles, so that the lane mask stays in the doubles' vectors.
    alignas(64) double count[kLanes] = {};
  };

  // One block: its rows are 16-bit offsets from `base` or 32-bit indices (Index), the same sum.
  // Rows below the block's shortest count hold a neighbour in every lane and need no mask; only
  // the rows after it (usually a few) test m against each lane's count.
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
    LaneSums s;
    std::uint32_t shortest = lanes == kLanes ? length : 0;
    for (std::size_t k = 0; k < kLanes; ++k) {
      for (int d = 0; d < D; ++d) s.xi[d][k] = k < lanes ? x[d][first + k] : 0.0;
      if constexpr (kMixed) s.si[k] = k < lanes ? species[first + k] * ns : 0;
      s.count[k] = k < lanes ? static_cast<double>(counts[first + k]) : 0.0;
      if (k < lanes) shortest = std::min(shortest, counts[first + k]);
    }
    rows_sum<kTally, kMixed, false>(rows, base, 0, shortest, species, params, x, s);
    rows_sum<kTally, kMixed, true>(rows, base, shortest, length, species, params, x, s);
    for (std::size_t k = 0; k < lanes; ++k) {
      const std::size_t i = first + k;
      for (int d = 0; d < D; ++d) f[d][i] += s.fi[d][k];
      if constexpr (kTally) {
        // Each pair appears in both partners' rows: half of its energy and virial to each.
        pe[i] += 0.5 * s.energy[k];
        for (int c = 0; c < kSym; ++c) vir[c][i] += 0.5 * s.w[c][k];
      }
    }
  }

  // Rows m_begin..m_end of one block into its lane sums; kMasked: lanes whose count is at most m
  // (padding) add nothing.
  template <bool kTally, bool kMixed, bool kMasked, typename Index>
  [[gnu::always_inline]] static inline void rows_sum(
      const Index* __restrict rows, std::uint32_t base, std::uint32_t m_begin, std::uint32_t m_end,
      const int* __restrict species, const typename Potential::Pair* __restrict params,
      const std::array<const double*, D>& x, LaneSums& s) {
    for (std::uint32_t m = m_begin; m < m_end; ++m) {
      alignas(64) double xj[D][kLanes];
      alignas(64) std::uint32_t jm[kLanes];
      gather_lanes<D>(rows + m * kLanes, base, x, xj, jm);
      const double mm = static_cast<double>(m);
#pragma omp simd aligned(xj : 64)
      for (std::size_t k = 0; k < kLanes; ++k) {
        double dx[D], r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          dx[d] = s.xi[d][k] - xj[d][k];
          r2 += dx[d] * dx[d];
        }
        const auto& pp = kMixed ? params[s.si[k] + species[jm[k]]] : params[0];
        bool inside = r2 < pp.rc2;
        if constexpr (kMasked) inside = inside & (mm < s.count[k]);
        const PairTerm t = Potential::evaluate(r2, pp);
        const double fr = inside ? t.force_over_r : 0.0;
        for (int d = 0; d < D; ++d) s.fi[d][k] += fr * dx[d];
        if constexpr (kTally) {
          s.energy[k] += inside ? t.energy : 0.0;
          int c = 0;
          for (int a = 0; a < D; ++a) s.w[c++][k] += dx[a] * dx[a] * fr;
          for (int a = 0; a < D; ++a)
            for (int e = a + 1; e < D; ++e) s.w[c++][k] += dx[a] * dx[e] * fr;
        }
      }
    }
  }

  int n_species_;
  std::vector<typename Potential::Pair> params_;
};

}  // namespace macromd
