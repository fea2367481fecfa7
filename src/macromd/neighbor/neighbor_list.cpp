#include "macromd/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "macromd/core/boundary_rules.hpp"
#include "macromd/core/error.hpp"

namespace macromd {

namespace {

// A rebuild is where an unstable run is caught: a position that is no longer finite.
template <int D>
void require_finite_positions(const System<D>& system) {
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i)
    for (int d = 0; d < D; ++d)
      if (!std::isfinite(p.x[d][i]))
        throw RunError(fmt::format(
            "the run went unstable at step {}: particle {} has a non-finite {} coordinate "
            "(reduce the timestep or check for overlapping particles)",
            system.step, p.id[i], kAxisName[d]));
}

}  // namespace

template <int D>
bool NeighborList<D>::needs_rebuild(const System<D>& system) const {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  if (x_at_build_[0].size() != n) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  bool moved_too_far = false;
#pragma omp parallel for schedule(static) reduction(|| : moved_too_far)
  for (std::size_t i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double dx = p.x[d][i] - x_at_build_[d][i];
      r2 += dx * dx;
    }
    moved_too_far = moved_too_far || !(r2 <= limit2);  // a NaN also forces a rebuild
  }
  return moved_too_far || any_escaped(system);
}

template <int D>
bool NeighborList<D>::update_if_needed(System<D>& system) {
  if (needs_rebuild(system)) {
    rebuild(system);
    return true;
  }
  halo_.update(system.particles);
  return false;
}

template <int D>
void NeighborList<D>::sort_in_cell_order(System<D>& system) {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  grid_.define(system.box.lo, system.box.hi, cutoff_ + skin_);
  grid_.bin(p.x, n);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  for (std::size_t c = 0; c < grid_.cell_count(); ++c)
    for (std::uint32_t i : grid_.members(c)) order.push_back(i);
  p.permute(order);
}

template <int D>
void NeighborList<D>::rebuild(System<D>& system) {
  auto& p = system.particles;
  p.clear_ghosts();
  require_finite_positions(system);
  last_removed_ = remove_escaped(system);
  wrap_periodic_axes(system);
  const double range = cutoff_ + skin_;
  sort_in_cell_order(system);
  halo_.build(p, system.box, range);

  Vec<D> lo = system.box.lo, hi = system.box.hi;
  for (int d = 0; d < D; ++d) {
    if (!system.box.periodic(d)) continue;
    lo[d] -= range;
    hi[d] += range;
  }
  grid_.define(lo, hi, range);
  grid_.bin(p.x, p.size());

  const std::size_t n = p.n_local();
  count_.assign(n, 0);
  if (stride_ == 0) stride_ = 16;
  while (!fill(system)) {
  }
  for (int d = 0; d < D; ++d) x_at_build_[d].assign(p.x[d].begin(), p.x[d].begin() + n);
  ++rebuilds_;
}

template <int D>
bool NeighborList<D>::fill(const System<D>& system) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  table_.resize(n * stride_);
  const double range2 = (cutoff_ + skin_) * (cutoff_ + skin_);
  const auto cells = grid_.cell_index();
  std::size_t longest = 0;
#pragma omp parallel for schedule(static) reduction(max : longest)
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<int, D> home = grid_.coords_of(cells[i]);
    std::uint32_t* row = table_.data() + i * stride_;
    std::size_t k = 0;
    std::array<int, D> c;
    // Visit the 3^D cells around `home`, lowest axis fastest.
    for (int s = 0; s < (D == 2 ? 9 : 27); ++s) {
      int rest = s;
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        c[d] = home[d] + rest % 3 - 1;
        rest /= 3;
        inside = inside && c[d] >= 0 && c[d] < grid_.cells_along(d);
      }
      if (!inside) continue;
      for (const std::uint32_t j : grid_.members(grid_.index_of(c))) {
        if (j == i) continue;
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          const double dx = p.x[d][i] - p.x[d][j];
          r2 += dx * dx;
        }
        if (r2 < range2) {
          if (k < stride_) row[k] = j;
          ++k;
        }
      }
    }
    count_[i] = static_cast<std::uint32_t>(k);
    longest = std::max(longest, k);
  }
  if (longest <= stride_) return true;
  stride_ = longest + longest / 8 + 4;
  return false;
}

template <int D>
std::size_t NeighborList<D>::total_pairs() const {
  return std::accumulate(count_.begin(), count_.end(), std::size_t{0});
}

template class NeighborList<2>;
template class NeighborList<3>;

}  // namespace macromd
