#include "macromd/domain/periodic_halo.hpp"

#include <cassert>
#include <cmath>

namespace macromd {

template <int D>
void PeriodicHalo<D>::build(Particles<D>& particles, const Box<D>& box, double width) {
  particles.clear_ghosts();
  source_.clear();
  for (auto& s : shift_) s.clear();

  const std::size_t n_local = particles.n_local();
  for (int d = 0; d < D; ++d) {
    if (!box.periodic(d)) continue;
    const double length = box.length(d);
    assert(width <= length);
    const double near_lo = box.lo[d] + width;
    const double near_hi = box.hi[d] - width;
    // Particles present before this axis: owned ones and ghosts of earlier axes, so that a
    // corner image is the ghost of an edge ghost.
    const std::size_t n_before = particles.size();
    for (std::size_t i = 0; i < n_before; ++i) {
      const double xi = particles.x[d][i];
      for (const double sign : {+1.0, -1.0}) {
        if (sign > 0 ? !(xi < near_lo) : !(xi >= near_hi)) continue;
        Vec<D> shift{};
        std::uint32_t src = static_cast<std::uint32_t>(i);
        if (i >= n_local) {
          const std::size_t g = i - n_local;
          src = source_[g];
          for (int e = 0; e < D; ++e) shift[e] = shift_[e][g];
        }
        shift[d] += sign * length;
        // The ghost is made from the owned source, so its position is source + total shift.
        particles.add_ghost(src, shift);
        source_.push_back(src);
        for (int e = 0; e < D; ++e) shift_[e].push_back(shift[e]);
      }
    }
  }
}

template <int D>
void PeriodicHalo<D>::update(Particles<D>& particles) const {
  const std::size_t n_local = particles.n_local();
  const std::size_t n_ghost = source_.size();
  for (int d = 0; d < D; ++d) {
    double* __restrict x = particles.x[d].data();
    double* __restrict v = particles.v[d].data();
    const double* __restrict shift = shift_[d].data();
    const std::uint32_t* __restrict src = source_.data();
#pragma omp parallel for schedule(static)
    for (std::size_t g = 0; g < n_ghost; ++g) {
      x[n_local + g] = x[src[g]] + shift[g];
      v[n_local + g] = v[src[g]];
    }
  }
}

template class PeriodicHalo<2>;
template class PeriodicHalo<3>;

}  // namespace macromd
