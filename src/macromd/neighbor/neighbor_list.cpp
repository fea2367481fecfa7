#include "macromd/neighbor/neighbor_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>

#include "macromd/core/error.hpp"
#include "macromd/core/instability_error.hpp"

namespace macromd {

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
  count_.assign(n, 0);
  block_length_.assign((n + kLanes - 1) / kLanes, 0);
  if (stride_ == 0) stride_ = 16;
  exclusions_.build(system.bonds, std::span<const std::int64_t>(p.id.data(), n));
  exclusion_changes_at_build_ = system.exclusion_changes;
  if (exclusions_.empty()) {
    while (!fill<false>(system)) {
    }
  } else {
    while (!fill<true>(system)) {
    }
  }
  pad_rows();
  for (int d = 0; d < D; ++d) x_at_build_[d].assign(p.x[d].begin(), p.x[d].begin() + n);
  ++rebuilds_;
}

template <int D>
void NeighborList<D>::write_state(StateWriter& out) const {
  out.tag("neighbor list");
  out.put(rebuilds_);
  out.put<std::uint64_t>(stride_);
  out.put(exclusion_changes_at_build_);
  for (int d = 0; d < D; ++d) out.put_vector(x_at_build_[d]);
}

template <int D>
typename NeighborList<D>::SavedState NeighborList<D>::saved_state() const {
  return {rebuilds_, stride_, exclusion_changes_at_build_, x_at_build_};
}

template <int D>
void NeighborList<D>::write_state(StateWriter& out, const SavedState& state) {
  out.tag("neighbor list");  // the bytes of write_state(out) above
  out.put(state.rebuilds);
  out.put(state.stride);
  out.put(state.exclusion_changes_at_build);
  for (int d = 0; d < D; ++d) out.put_vector(state.x_at_build[d]);
}

template <int D>
typename NeighborList<D>::SavedState NeighborList<D>::read_state(StateReader& in) {
  in.expect("neighbor list");
  SavedState state;
  state.rebuilds = in.get<std::int64_t>();
  state.stride = in.get<std::uint64_t>();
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
  stride_ = state.stride;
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
template <bool kExclude>
bool NeighborList<D>::fill(const System<D>& system) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  table_.resize(block_length_.size() * stride_ * kLanes);
  const double range2 = (cutoff_ + skin_) * (cutoff_ + skin_);
  const std::size_t n_cells = grid_.cell_count();
  std::size_t longest = 0;
#pragma omp parallel reduction(max : longest)
  {
    // Candidates of one cell: the particles of the 3^D cells around it, copied contiguously so
    // that each owned particle of the cell scans them at unit stride.
    std::vector<std::uint32_t> cand, selected;
    std::array<std::vector<double>, D> cx;
    std::vector<double> r2s;
#pragma omp for schedule(dynamic, 64)
    for (std::size_t c = 0; c < n_cells; ++c) {
      const auto members = grid_.members(c);
      if (members.empty() || members[0] >= n) continue;  // owned members come first
      cand.clear();
      for (auto& col : cx) col.clear();
      const std::array<int, D> home = grid_.coords_of(c);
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
      const std::size_t n_cand = cand.size();
      r2s.resize(n_cand);
      selected.resize(n_cand);
      for (const std::uint32_t i : members) {
        if (i >= n) break;
        double xi[D];
        for (int d = 0; d < D; ++d) xi[d] = p.x[d][i];
        // Distances first (a loop the compiler vectorises), then a branch-free compaction.
        double* __restrict r2 = r2s.data();
#pragma omp simd
        for (std::size_t q = 0; q < n_cand; ++q) {
          double sum = 0.0;
          for (int d = 0; d < D; ++d) {
            const double dx = xi[d] - cx[d][q];
            sum += dx * dx;
          }
          r2[q] = sum;
        }
        std::size_t k = 0;
        for (std::size_t q = 0; q < n_cand; ++q) {
          selected[k] = cand[q];
          k += static_cast<std::size_t>(r2[q] < range2) & static_cast<std::size_t>(cand[q] != i);
        }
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
        std::uint32_t* out = table_.data() + (i / kLanes) * stride_ * kLanes + i % kLanes;
        const std::size_t kept = std::min(k, stride_);
        for (std::size_t m = 0; m < kept; ++m) out[m * kLanes] = selected[m];
        count_[i] = static_cast<std::uint32_t>(k);
        longest = std::max(longest, k);
      }
    }
  }
  if (longest <= stride_) return true;
  stride_ = longest + longest / 8 + 4;
  return false;
}

template <int D>
void NeighborList<D>::pad_rows() {
  const std::size_t n = count_.size();
  const std::size_t n_blocks = block_length_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < n_blocks; ++b) {
    std::uint32_t longest = 0;
    for (std::size_t k = 0; k < kLanes; ++k) {
      const std::size_t i = b * kLanes + k;
      if (i < n) longest = std::max(longest, count_[i]);
    }
    block_length_[b] = longest;
    for (std::size_t k = 0; k < kLanes; ++k) {
      const std::size_t i = b * kLanes + k;
      const std::uint32_t from = i < n ? count_[i] : 0;
      for (std::uint32_t m = from; m < longest; ++m)
        table_[(b * stride_ + m) * kLanes + k] = far_index_;
    }
  }
}

template <int D>
std::vector<std::uint32_t> NeighborList<D>::neighbors_of(std::size_t i) const {
  std::vector<std::uint32_t> out(count_[i]);
  for (std::size_t m = 0; m < out.size(); ++m) out[m] = neighbor(i, m);
  return out;
}

template <int D>
std::size_t NeighborList<D>::total_pairs() const {
  return std::accumulate(count_.begin(), count_.end(), std::size_t{0});
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace macromd
