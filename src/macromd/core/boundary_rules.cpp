#include "macromd/core/boundary_rules.hpp"

#include <cmath>
#include <vector>

namespace macromd {

double wrap_periodic(double x, double lo, double length) {
  double w = x - length * std::floor((x - lo) / length);
  // Round-off can land exactly on lo + length; that point belongs to lo.
  if (w >= lo + length) w -= length;
  if (w < lo) w = lo;
  return w;
}

template <int D>
void wrap_periodic_axes(System<D>& system) {
  auto& p = system.particles;
  for (int d = 0; d < D; ++d) {
    if (!system.box.periodic(d)) continue;
    const double lo = system.box.lo[d], length = system.box.length(d);
    double* x = p.x[d].data();
    int* image = p.image[d].data();
    const std::size_t n = p.n_local();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double w = wrap_periodic(x[i], lo, length);
      // The shift is a whole number of box lengths (up to round-off): count it as images.
      if (w != x[i]) image[i] += static_cast<int>(std::lround((x[i] - w) / length));
      x[i] = w;
    }
  }
}

template <int D>
void reflect_at_walls(System<D>& system) {
  auto& p = system.particles;
  const std::size_t n = p.n_local();
  for (int d = 0; d < D; ++d) {
    if (system.box.boundary[d] != Boundary::kReflecting) continue;
    const double lo = system.box.lo[d], hi = system.box.hi[d];
    double* __restrict x = p.x[d].data();
    double* __restrict v = p.v[d].data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (x[i] < lo) {
        x[i] = 2.0 * lo - x[i];
        v[i] = -v[i];
      } else if (x[i] > hi) {
        x[i] = 2.0 * hi - x[i];
        v[i] = -v[i];
      }
    }
  }
}

template <int D>
bool any_escaped(const System<D>& system) {
  const auto& p = system.particles;
  const std::size_t n = p.n_local();
  bool escaped = false;
  for (int d = 0; d < D; ++d) {
    if (system.box.boundary[d] != Boundary::kOpen) continue;
    const double lo = system.box.lo[d], hi = system.box.hi[d];
    const double* x = p.x[d].data();
#pragma omp parallel for schedule(static) reduction(|| : escaped)
    for (std::size_t i = 0; i < n; ++i) escaped = escaped || x[i] < lo || x[i] > hi;
  }
  return escaped;
}

template <int D>
std::int64_t remove_escaped(System<D>& system) {
  if (!any_escaped(system)) return 0;
  auto& p = system.particles;
  std::vector<char> remove(p.n_local(), 0);
  std::int64_t removed = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    for (int d = 0; d < D; ++d) {
      if (system.box.boundary[d] != Boundary::kOpen) continue;
      if (p.x[d][i] < system.box.lo[d] || p.x[d][i] > system.box.hi[d]) {
        remove[i] = 1;
        ++removed;
        break;
      }
    }
  }
  p.remove_flagged(remove);
  system.lost += removed;
  return removed;
}

template void wrap_periodic_axes<2>(System<2>&);
template void wrap_periodic_axes<3>(System<3>&);
template void reflect_at_walls<2>(System<2>&);
template void reflect_at_walls<3>(System<3>&);
template bool any_escaped<2>(const System<2>&);
template bool any_escaped<3>(const System<3>&);
template std::int64_t remove_escaped<2>(System<2>&);
template std::int64_t remove_escaped<3>(System<3>&);

}  // namespace macromd
