#include "macromd/neighbor/neighbor_list.hpp"

#include <fmt/format.h>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>

#include "macromd/core/error.hpp"
#include "macromd/core/instability_error.hpp"

namespace macromd {
namespace {

// The candidates closer than sqrt(range2) to xi, but i itself, in candidate order, written to
// `out` (room for cand.size() + 8 entries); returns how many. r^2 is summed over the axes in
// order, as everywhere else, so that a pair is in or out the same on every path.
template <int D>
std::size_t select_within(const double* xi, std::uint32_t i, const std::vector<std::uint32_t>& cand,
                          const std::array<std::vector<double>, D>& cx, double range2,
                          std::uint32_t* __restrict out) {
  const std::size_t n_cand = cand.size();
  std::size_t k = 0, q = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
  // Eight candidates at a time: distances, a mask of the near ones, and the compress
  // instruction packing their indices into the row (in a register, then one store: the memory
  // form of the compress is slow on AMD's Zen 4).
  const __m512d limit = _mm512_set1_pd(range2);
  const __m256i self = _mm256_set1_epi32(static_cast<int>(i));
  __m512d at[D];
  for (int d = 0; d < D; ++d) at[d] = _mm512_set1_pd(xi[d]);
  for (; q + 8 <= n_cand; q += 8) {
    __m512d r2 = _mm512_setzero_pd();
    for (int d = 0; d < D; ++d) {
      const __m512d dx = _mm512_sub_pd(at[d], _mm512_loadu_pd(cx[d].data() + q));
      r2 = _mm512_add_pd(r2, _mm512_mul_pd(dx, dx));
    }
    const __m256i js = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cand.data() + q));
    const __mmask8 keep = _mm512_cmp_pd_mask(r2, limit, _CMP_LT_OQ) &
                          static_cast<__mmask8>(~_mm256_cmpeq_epi32_mask(js, self));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + k), _mm256_maskz_compress_epi32(keep, js));
    k += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(keep)));
  }
#endif
  for (; q < n_cand; ++q) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double dx = xi[d] - cx[d][q];
      r2 += dx * dx;
    }
    out[k] = cand[q];
    k += static_cast<std::size_t>(r2 < range2) & static_cast<std::size_t>(cand[q] != i);
  }
  return k;
}

}  // namespace

template <int D>
double NeighborList<D>::max_displacement2(const System<D>& system) const {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (std::size_t i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double dx = p.x[d][i] - x_at_build_[d][i];
      r2 += dx * dx;
    }
    // A NaN must not hide behind max(): report it as infinitely far.
    worst = std::max(worst, r2 == r2 ? r2 : std::numeric_limits<double>::infinity());
  }
  return worst;
}

template <int D>
void NeighborList<D>::require_no_missed_pairs(const System<D>& system) const {
  // Checked every step, the displacement since the build first exceeds skin/2; if it already
  // exceeds the whole skin, one step moved a particle by more than skin/2 and pairs may have
  // been missed: the state can no longer be trusted.
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += std::pow(p.x[d][i] - x_at_build_[d][i], 2);
    if (!(r2 <= skin_ * skin_))
      throw InstabilityError(fmt::format(
          "the run went unstable at step {}: particle {} moved {:.4g} in one step, more than "
          "half the neighbour skin ({}) (reduce the timestep, or check for overlapping "
          "particles or a tool moving too fast)",
          system.step, p.id[i], std::sqrt(r2), 0.5 * skin_));
  }
}

template <int D>
bool NeighborList<D>::stale(const System<D>& system) const {
  const std::size_t n = system.particles.n_local();
  if (x_at_build_[0].size() != n) return true;
  if (system.exclusion_changes != exclusion_changes_at_build_) return true;  // a bond broke
  const double moved2 = max_displacement2(system);
  if (moved2 > skin_ * skin_) require_no_missed_pairs(system);
  return moved2 > 0.25 * skin_ * skin_;
}

template <int D>
void NeighborList<D>::add_far_ghost(System<D>& system) {
  // The far ghost sits well outside any box, at a distance whose powers neither overflow nor
  // become denormal in a force evaluation.
  auto& p = system.particles;
  Vec<D> far = system.box.hi;
  for (int d = 0; d < D; ++d) far[d] += 1e6 * (1.0 + system.box.length(d));
  far_index_ = static_cast<std::uint32_t>(p.size());
  p.add_far_ghost(far);
}

template <int D>
void NeighborList<D>::build(System<D>& system) {
  auto& p = system.particles;
  grid_.define_for(system.box, cutoff_ + skin_);
  grid_.bin(p.x, p.size());
  add_far_ghost(system);  // after binning: it is in no cell

  const std::size_t n = p.n_local();
  exclusions_.build(system.bonds, std::span<const std::int64_t>(p.id.data(), n));
  exclusion_changes_at_build_ = system.exclusion_changes;
  if (exclusions_.empty())
    fill<false>(system);
  else
    fill<true>(system);
  for (int d = 0; d < D; ++d) x_at_build_[d].assign(p.x[d].begin(), p.x[d].begin() + n);
  ++rebuilds_;
}

template <int D>
void NeighborList<D>::write_state(StateWriter& out) const {
  out.tag("neighbor list");
  out.put(rebuilds_);
  out.put<std::uint64_t>(longest_row_);  // a hint only: restore() builds the rows again
  out.put(exclusion_changes_at_build_);
  for (int d = 0; d < D; ++d) out.put_vector(x_at_build_[d]);
}

template <int D>
typename NeighborList<D>::SavedState NeighborList<D>::saved_state() const {
  return {rebuilds_, longest_row_, exclusion_changes_at_build_, x_at_build_};
}

template <int D>
void NeighborList<D>::write_state(StateWriter& out, const SavedState& state) {
  out.tag("neighbor list");  // the bytes of write_state(out) above
  out.put(state.rebuilds);
  out.put(state.longest_row);
  out.put(state.exclusion_changes_at_build);
  for (int d = 0; d < D; ++d) out.put_vector(state.x_at_build[d]);
}

template <int D>
typename NeighborList<D>::SavedState NeighborList<D>::read_state(StateReader& in) {
  in.expect("neighbor list");
  SavedState state;
  state.rebuilds = in.get<std::int64_t>();
  state.longest_row = in.get<std::uint64_t>();
  state.exclusion_changes_at_build = in.get<std::int64_t>();
  for (int d = 0; d < D; ++d) state.x_at_build[d] = in.get_vector<double>();
  return state;
}

template <int D>
void NeighborList<D>::restore(StateReader& in, System<D>& system,
                              const std::function<void()>& make_ghosts) {
  restore(read_state(in), system, make_ghosts);
}

template <int D>
void NeighborList<D>::restore(SavedState state, System<D>& system,
                              const std::function<void()>& make_ghosts) {
  // state.longest_row is a hint only: the build below finds the rows again.
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  std::array<std::vector<double>, D> now;
  for (int d = 0; d < D; ++d) {
    if (state.x_at_build[d].size() != n || p.x[d].size() != n)
      throw RunError("the saved neighbour list is of another number of particles");
    now[d] = std::move(p.x[d]);
    p.x[d] = std::move(state.x_at_build[d]);
  }
  make_ghosts();
  build(system);
  for (int d = 0; d < D; ++d) std::copy(now[d].begin(), now[d].end(), p.x[d].begin());
  rebuilds_ = state.rebuilds;
  exclusion_changes_at_build_ = state.exclusion_changes_at_build;
}

template <int D>
void NeighborList<D>::gather_candidates(std::size_t cell, const Particles<D>& p,
                                        std::vector<std::uint32_t>& cand,
                                        std::array<std::vector<double>, D>& cx) const {
  // The particles of the 3^D cells around `cell`, in stencil order and each cell's in index
  // order, copied contiguously so that each owned particle of the cell scans them at unit
  // stride. This order is the order of every row, hence of every force sum.
  cand.clear();
  for (auto& col : cx) col.clear();
  const std::array<int, D> home = grid_.coords_of(cell);
  std::array<int, D> at;
  for (int s = 0; s < (D == 2 ? 9 : 27); ++s) {
    int rest = s;
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      at[d] = home[d] + rest % 3 - 1;
      rest /= 3;
      inside = inside && at[d] >= 0 && at[d] < grid_.cells_along(d);
    }
    if (!inside) continue;
    for (const std::uint32_t j : grid_.members(grid_.index_of(at))) {
      cand.push_back(j);
      for (int d = 0; d < D; ++d) cx[d].push_back(p.x[d][j]);
    }
  }
}

template <int D>
template <bool kExclude>
void NeighborList<D>::fill(const System<D>& system) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  table_.reset(n);
  const double range2 = (cutoff_ + skin_) * (cutoff_ + skin_);
  const std::span<const std::uint32_t> cell_of = grid_.cell_index();
  const std::size_t n_blocks = table_.blocks();
  const std::size_t n_chunks = table_.chunks();
  std::size_t longest = 0;
#pragma omp parallel reduction(max : longest)
  {
    std::vector<std::uint32_t> cand;
    std::array<std::vector<double>, D> cx;
    std::array<std::vector<std::uint32_t>, kLanes> rows;
    NeighborTable::ChunkBuilder builder;
    // The cell whose candidates `cand` holds: the owned particles are sorted by cell, so
    // consecutive particles mostly share it.
    std::size_t gathered = std::numeric_limits<std::size_t>::max();
#pragma omp for schedule(dynamic, 1)
    for (std::size_t chunk = 0; chunk < n_chunks; ++chunk) {
      builder.clear();
      const std::size_t first_block = chunk * NeighborTable::kChunkBlocks;
      const std::size_t last_block = std::min(n_blocks, first_block + NeighborTable::kChunkBlocks);
      for (std::size_t b = first_block; b < last_block; ++b) {
        const std::size_t lanes = std::min(kLanes, n - b * kLanes);
        for (std::size_t lane = 0; lane < lanes; ++lane) {
          const std::size_t i = b * kLanes + lane;
          if (cell_of[i] != gathered) {
            gathered = cell_of[i];
            gather_candidates(gathered, p, cand, cx);
          }
          std::vector<std::uint32_t>& selected = rows[lane];
          selected.resize(cand.size() + kLanes);  // room for a whole vector's store at the end
          double xi[D];
          for (int d = 0; d < D; ++d) xi[d] = p.x[d][i];
          std::size_t k = select_within<D>(xi, static_cast<std::uint32_t>(i), cand, cx, range2,
                                           selected.data());
          if constexpr (kExclude) {
            // Drop the bonded partners (every copy: ghosts carry their source's id), in order.
            const auto excluded = exclusions_.of(i);
            if (!excluded.empty()) {
              std::size_t kept = 0;
              for (std::size_t m = 0; m < k; ++m) {
                const std::int64_t id = p.id[selected[m]];
                if (!std::binary_search(excluded.begin(), excluded.end(), id))
                  selected[kept++] = selected[m];
              }
              k = kept;
            }
          }
          selected.resize(k);
          longest = std::max(longest, k);
        }
        builder.add_block(table_, b, rows, lanes, far_index_);
      }
      builder.store(table_, chunk);
    }
  }
  longest_row_ = longest;
}

template <int D>
std::vector<std::uint32_t> NeighborList<D>::neighbors_of(std::size_t i) const {
  std::vector<std::uint32_t> out(count(i));
  for (std::size_t m = 0; m < out.size(); ++m) out[m] = neighbor(i, m);
  return out;
}

template <int D>
std::size_t NeighborList<D>::total_pairs() const {
  const std::uint32_t* counts = table_.counts();
  return std::accumulate(counts, counts + table_.size(), std::size_t{0});
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace macromd
