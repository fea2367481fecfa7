#include "macromd/force/bond_force.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "macromd/core/error.hpp"
#include "macromd/core/instability_error.hpp"

namespace macromd {
namespace {

// Owned index of each id: a dense table over the id range when ids are compact (as
// build_model numbers them), a sorted one otherwise.
class IdIndex {
 public:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  explicit IdIndex(std::span<const std::int64_t> ids) {
    if (ids.empty()) return;
    const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
    lo_ = *lo;
    const auto range = static_cast<std::uint64_t>(*hi - *lo);
    if (range < 4 * ids.size() + 1024) {
      dense_.assign(range + 1, kAbsent);
      for (std::size_t i = 0; i < ids.size(); ++i)
        dense_[static_cast<std::size_t>(ids[i] - lo_)] = static_cast<std::uint32_t>(i);
    } else {
      sorted_.reserve(ids.size());
      for (std::size_t i = 0; i < ids.size(); ++i)
        sorted_.emplace_back(ids[i], static_cast<std::uint32_t>(i));
      std::sort(sorted_.begin(), sorted_.end());
    }
  }

  [[nodiscard]] std::uint32_t operator()(std::int64_t id) const {
    if (!dense_.empty()) {
      if (id < lo_ || static_cast<std::uint64_t>(id - lo_) >= dense_.size()) return kAbsent;
      return dense_[static_cast<std::size_t>(id - lo_)];
    }
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(),
                                     std::pair<std::int64_t, std::uint32_t>(id, 0));
    return it != sorted_.end() && it->first == id ? it->second : kAbsent;
  }

 private:
  std::int64_t lo_ = 0;
  std::vector<std::uint32_t> dense_;
  std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_;
};

}  // namespace

template <int D>
BondForce<D>::BondForce(const PairTable& pairs) : pair_(std::in_place, pairs) {}

template <int D>
void BondForce<D>::refresh(const System<D>& system, const NeighborList<D>& neighbors) const {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  const std::size_t n_bonds = system.bonds.size();
  const IdIndex index_of(std::span<const std::int64_t>(p.id.data(), n));

  // The ghosts of each owned particle (ghost g is particle n + g and carries its source's id;
  // the far ghost's id, -1, is no particle's), found by id as an MPI halo would need.
  const std::size_t n_all = p.size();
  ghost_start_.assign(n + 1, 0);
  foreign_.clear();
  for (std::size_t g = n; g < n_all; ++g) {
    if (const std::uint32_t src = index_of(p.id[g]); src != IdIndex::kAbsent)
      ++ghost_start_[src + 1];
    else
      foreign_.emplace_back(p.id[g], static_cast<std::uint32_t>(g));
  }
  for (std::size_t i = 0; i < n; ++i) ghost_start_[i + 1] += ghost_start_[i];
  ghosts_.resize(ghost_start_[n]);
  fill_.assign(ghost_start_.begin(), ghost_start_.end() - 1);
  for (std::size_t g = n; g < n_all; ++g)
    if (const std::uint32_t src = index_of(p.id[g]); src != IdIndex::kAbsent)
      ghosts_[fill_[src]++] = static_cast<std::uint32_t>(g);
  // Ghosts of particles another rank owns (a distributed run's halo), by id: the copies through
  // which this rank reaches the partners it does not own. Empty in a serial run.
  std::sort(foreign_.begin(), foreign_.end());

  const auto distance2 = [&](std::size_t i, std::size_t j) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += (p.x[d][i] - p.x[d][j]) * (p.x[d][i] - p.x[d][j]);
    return r2;
  };
  // The copy of `id` nearest to particle `from`: the owned one `owned` (if present) and its
  // ghosts, or else the foreign ghosts of that id; kAbsent when there is none.
  const auto nearest = [&](std::size_t from, std::int64_t id, std::uint32_t owned) {
    std::uint32_t best = owned;
    if (owned != IdIndex::kAbsent) {
      double best_r2 = distance2(from, owned);
      for (std::uint32_t m = ghost_start_[owned]; m < ghost_start_[owned + 1]; ++m)
        if (const double r2 = distance2(from, ghosts_[m]); r2 < best_r2) {
          best = ghosts_[m];
          best_r2 = r2;
        }
      return best;
    }
    double best_r2 = std::numeric_limits<double>::infinity();
    auto it = std::lower_bound(foreign_.begin(), foreign_.end(),
                               std::pair<std::int64_t, std::uint32_t>(id, 0));
    for (; it != foreign_.end() && it->first == id; ++it)
      if (const double r2 = distance2(from, it->second); r2 < best_r2) {
        best = it->second;
        best_r2 = r2;
      }
    return best;
  };

  // Slots: the unbroken bonds with an end this rank owns and a copy of the other end present
  // (not one that left through an open face; on several ranks, parallel/rank_bonds stops a run
  // whose partner is alive but beyond the ghost layer), by owned index of a (of b when only b
  // is owned here): a counting sort, stable in bond order. Per bond, where its a and the copy of
  // b nearest to a are (a serial run owns a, and b too).
  index_a_.resize(n_bonds);
  at_a_.resize(n_bonds);
  at_b_.resize(n_bonds);
  std::vector<std::uint32_t>& first = fill_;
  first.assign(n + 1, 0);
  for (std::size_t k = 0; k < n_bonds; ++k) {
    const Bond& bond = system.bonds[k];
    index_a_[k] = IdIndex::kAbsent;
    if (bond.broken) continue;
    const std::uint32_t ia = index_of(bond.a), ib = index_of(bond.b);
    if (ia != IdIndex::kAbsent) {
      at_a_[k] = ia;
      at_b_[k] = nearest(ia, bond.b, ib);
    } else if (ib != IdIndex::kAbsent) {
      at_a_[k] = nearest(ib, bond.a, IdIndex::kAbsent);
      at_b_[k] = ib;
    } else {
      continue;
    }
    if (at_a_[k] == IdIndex::kAbsent || at_b_[k] == IdIndex::kAbsent) continue;
    index_a_[k] = ia != IdIndex::kAbsent ? ia : ib;
    ++first[index_a_[k] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
  const std::size_t n_slots = first[n];
  for (auto* c : {&bond_, &a_, &b_, &b_copy_}) c->resize(n_slots);
  for (auto* c : {&rest_length_, &stiffness_, &damping_, &max_stretch_}) c->resize(n_slots);
  for (auto* c : {&excluded_, &broken_, &broke_}) c->assign(n_slots, 0);

  for (std::size_t k = 0; k < n_bonds; ++k) {
    if (index_a_[k] == IdIndex::kAbsent) continue;
    const Bond& bond = system.bonds[k];
    const std::uint32_t a_at = at_a_[k], b_at = at_b_[k];
    // Any copy other than the nearest image is more than half a box length away along some
    // periodic axis: then the nearest image is missing from the ghosts (or the bond is longer
    // than half the box).
    for (int d = 0; d < D; ++d) {
      if (!system.box.periodic(d)) continue;
      const double dx = p.x[d][a_at] - p.x[d][b_at];
      if (std::abs(dx) > 0.5 * system.box.length(d))
        throw InstabilityError(fmt::format(
            "the run went unstable at step {}: the bond between particles {} and {} spans "
            "{:.4g} along {} across a periodic face, more than the ghost layer ({:.4g}) or "
            "half the box ({:.4g}) allows (stiffen the bonds, let them break, or enlarge the "
            "box)",
            system.step, bond.a, bond.b, system.box.length(d) - std::abs(dx), kAxisName[d],
            neighbors.cutoff() + neighbors.skin(), 0.5 * system.box.length(d)));
    }
    const std::uint32_t s = first[index_a_[k]]++;
    index_a_[k] = s;  // from now on: the bond's slot
    bond_[s] = static_cast<std::uint32_t>(k);
    a_[s] = a_at;
    // The velocity of b: its own where this rank owns it (a ghost's is the same number).
    const std::uint32_t ib = index_of(bond.b);
    b_[s] = ib != IdIndex::kAbsent ? ib : b_at;
    b_copy_[s] = b_at;
    rest_length_[s] = bond.rest_length;
    stiffness_[s] = bond.stiffness;
    damping_[s] = bond.damping;
    max_stretch_[s] = bond.break_strain * bond.rest_length;
    excluded_[s] = bond.exclude_lj;
  }

  // Each particle's slots, as a and as b, in bond order: the sums do not depend on the order
  // of the particles.
  // Only the ends this rank owns sum a bond; an end that is a ghost is summed by its owner,
  // which evaluates the same bond from its side.
  row_start_.assign(n + 1, 0);
  for (std::size_t s = 0; s < n_slots; ++s) {
    if (a_[s] < n) ++row_start_[a_[s] + 1];
    if (b_[s] < n) ++row_start_[b_[s] + 1];
  }
  for (std::size_t i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
  row_.resize(row_start_[n]);
  fill_.assign(row_start_.begin(), row_start_.end() - 1);
  for (std::size_t k = 0; k < n_bonds; ++k) {  // in bond order, whatever the indices
    const std::uint32_t s = index_a_[k];
    if (s == IdIndex::kAbsent) continue;
    if (a_[s] < n) row_[fill_[a_[s]]++] = 2 * s;
    if (b_[s] < n) row_[fill_[b_[s]]++] = 2 * s + 1;
  }

  key_epoch_ = p.layout_epoch();
  key_bonds_ = n_bonds;
}

template <int D>
template <bool kTally>
void BondForce<D>::evaluate(System<D>& system) const {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  const std::size_t n_slots = a_.size();
  for (auto& c : force_) c.resize(n_slots);
  if constexpr (kTally) {
    energy_.resize(n_slots);
    for (auto& c : virial_) c.resize(n_slots);
  }
  std::array<const double*, D> x, v;
  std::array<double*, D> f, fb;
  for (int d = 0; d < D; ++d) {
    x[d] = p.x[d].data();
    v[d] = p.v[d].data();
    f[d] = p.f[d].data();
    fb[d] = force_[d].data();
  }
  std::array<double*, kSym> wb{}, vir{};
  if constexpr (kTally)
    for (int c = 0; c < kSym; ++c) {
      wb[c] = virial_[c].data();
      vir[c] = p.virial[c].data();
    }
  double* __restrict eb = energy_.data();
  const std::uint32_t* __restrict a = a_.data();
  const std::uint32_t* __restrict b = b_.data();
  const std::uint32_t* __restrict b_copy = b_copy_.data();
  const double* __restrict r0 = rest_length_.data();
  const double* __restrict k = stiffness_.data();
  const double* __restrict c = damping_.data();
  const double* __restrict max_stretch = max_stretch_.data();
  const std::uint8_t* __restrict broken = broken_.data();
  std::uint8_t* __restrict broke = broke_.data();

  // Pass 1: each bond once, by one thread, which also decides whether it breaks. Branch-free,
  // so that it vectorises: a broken bond, or one breaking now, is computed and then zeroed.
  std::size_t n_broke = 0;
#pragma omp parallel for simd schedule(static) reduction(+ : n_broke)
  for (std::size_t s = 0; s < n_slots; ++s) {
    double dx[D], r2 = 0.0, dv_dx = 0.0;
    for (int d = 0; d < D; ++d) {
      dx[d] = x[d][a[s]] - x[d][b_copy[s]];
      r2 += dx[d] * dx[d];
      dv_dx += (v[d][a[s]] - v[d][b[s]]) * dx[d];
    }
    const double r = std::sqrt(r2);
    const double stretch = r - r0[s];
    const bool breaks = !broken[s] && stretch > max_stretch[s];
    const bool acts = !broken[s] && !breaks && r > 0.0;
    broke[s] = breaks;
    n_broke += breaks;
    // F/r along r_a - r_b: spring -k (r - r0) / r, dashpot -c ((v_a - v_b) . u) / r.
    const double inv_r = 1.0 / r;
    const double e = 0.5 * k[s] * stretch * stretch;
    const double fr = acts ? -(k[s] * stretch + c[s] * dv_dx * inv_r) * inv_r : 0.0;
    for (int d = 0; d < D; ++d) fb[d][s] = fr * dx[d];
    if constexpr (kTally) {
      eb[s] = acts ? e : 0.0;
      int m = 0;
      for (int i = 0; i < D; ++i) wb[m++][s] = dx[i] * dx[i] * fr;
      for (int i = 0; i < D; ++i)
        for (int j = i + 1; j < D; ++j) wb[m++][s] = dx[i] * dx[j] * fr;
    }
  }
  if (n_broke > 0) {  // for good: in this term and in the system
    for (std::size_t s = 0; s < n_slots; ++s) {
      if (!broke_[s]) continue;
      broken_[s] = 1;
      system.bonds[bond_[s]].broken = true;
    }
    give_back_pair_terms<kTally>(system);
  }

  // Pass 2: each particle sums its bonds in bond order, by one thread: deterministic.
  const std::uint32_t* start = row_start_.data();
  const std::uint32_t* row = row_.data();
  double* pe = p.pe.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double fi[D] = {}, ei = 0.0, wi[kSym] = {};
    for (std::uint32_t m = start[i]; m < start[i + 1]; ++m) {
      const std::uint32_t s = row[m] >> 1;
      const double sign = (row[m] & 1u) ? -1.0 : 1.0;
      for (int d = 0; d < D; ++d) fi[d] += sign * fb[d][s];
      if constexpr (kTally) {
        ei += eb[s];
        for (int q = 0; q < kSym; ++q) wi[q] += wb[q][s];
      }
    }
    for (int d = 0; d < D; ++d) f[d][i] += fi[d];
    if constexpr (kTally) {
      pe[i] += 0.5 * ei;
      for (int q = 0; q < kSym; ++q) vir[q][i] += 0.5 * wi[q];
    }
  }
}

// The bonds that broke in this evaluation (broke_) and excluded their pair: the pair's force,
// energy and virial at this step go into the bond's slot, which pass 2 sums, since the pair
// loop did not see the pair. The list rebuilds with the pair in it before the next step.
template <int D>
template <bool kTally>
void BondForce<D>::give_back_pair_terms(System<D>& system) const {
  const auto& p = system.particles;
  bool changed = false;
  for (std::size_t s = 0; s < a_.size(); ++s) {
    if (!broke_[s] || !excluded_[s]) continue;
    changed = true;
    if (!pair_) continue;
    double dx[D], r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      dx[d] = p.x[d][a_[s]] - p.x[d][b_copy_[s]];
      r2 += dx[d] * dx[d];
    }
    const PairTerm t = (*pair_)(p.species[a_[s]], p.species[b_[s]], r2);
    for (int d = 0; d < D; ++d) force_[d][s] = t.force_over_r * dx[d];
    if constexpr (kTally) {
      energy_[s] = t.energy;
      int m = 0;
      for (int i = 0; i < D; ++i) virial_[m++][s] = dx[i] * dx[i] * t.force_over_r;
      for (int i = 0; i < D; ++i)
        for (int j = i + 1; j < D; ++j) virial_[m++][s] = dx[i] * dx[j] * t.force_over_r;
    }
  }
  if (changed) ++system.exclusion_changes;
}

template <int D>
void BondForce<D>::compute(System<D>& system, const NeighborList<D>& neighbors, bool tally) const {
  if (system.bonds.empty()) return;
  if (key_epoch_ != system.particles.layout_epoch() || key_bonds_ != system.bonds.size())
    refresh(system, neighbors);
  tally ? evaluate<true>(system) : evaluate<false>(system);
}

template class BondForce<2>;
template class BondForce<3>;

}  // namespace macromd
