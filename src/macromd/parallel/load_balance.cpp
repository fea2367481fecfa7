#include "macromd/parallel/load_balance.hpp"

#include <algorithm>
#include <cmath>

namespace macromd {
namespace {

// Faces of one axis from the summed histogram `bins` over [lo, hi).
std::vector<double> faces_of(const std::vector<std::int64_t>& bins, double lo, double hi, int slabs,
                             double range) {
  const std::size_t n = bins.size();
  const double width = (hi - lo) / static_cast<double>(n);
  std::int64_t total = 0;
  for (const std::int64_t b : bins) total += b;
  std::vector<double> faces(static_cast<std::size_t>(slabs) + 1);
  faces.front() = lo;
  faces.back() = hi;
  std::size_t edge = 0;  // bins below the current face
  std::int64_t below = 0;
  for (int c = 1; c < slabs; ++c) {
    // The first edge at which below / total >= c / slabs, in integers (exact).
    while (edge < n && below * slabs < total * c) below += bins[edge++];
    faces[c] = total > 0 ? lo + width * static_cast<double>(edge)
                         : lo + (hi - lo) * c / slabs;  // nothing to balance: equal slabs
  }
  for (int c = 1; c < slabs; ++c) faces[c] = std::max(faces[c], faces[c - 1] + range);
  for (int c = slabs - 1; c >= 1; --c) faces[c] = std::min(faces[c], faces[c + 1] - range);
  return faces;
}

}  // namespace

template <int D>
std::array<std::vector<double>, D> balanced_faces(const Communicator& comm,
                                                  const ProcessorGrid<D>& grid,
                                                  const Particles<D>& particles,
                                                  std::span<const std::int64_t> cost,
                                                  double range) {
  std::array<std::vector<double>, D> faces;
  for (int d = 0; d < D; ++d) {
    const int slabs = grid.dims[d];
    if (slabs == 1) continue;
    const double lo = grid.box.lo[d], length = grid.box.length(d);
    const auto n_bins = static_cast<std::size_t>(
        std::clamp(std::ceil(16.0 * length / range), 16.0 * slabs, 65536.0));
    std::vector<std::int64_t> bins(n_bins, 0);
    const std::vector<double>& x = particles.x[d];
    for (std::size_t i = 0; i < particles.n_local(); ++i) {
      const double scaled = (x[i] - lo) / length * static_cast<double>(n_bins);
      const auto b =
          static_cast<std::size_t>(std::clamp(scaled, 0.0, static_cast<double>(n_bins - 1)));
      bins[b] += cost[i];
    }
    comm.sum_in_place(bins);
    faces[d] = faces_of(bins, lo, grid.box.hi[d], slabs, range);
  }
  return faces;
}

double imbalance_of(std::span<const double> values) {
  if (values.empty()) return 1.0;
  double max = 0.0, sum = 0.0;
  for (const double v : values) {
    max = std::max(max, v);
    sum += v;
  }
  return sum > 0.0 ? max / (sum / static_cast<double>(values.size())) : 1.0;
}

template std::array<std::vector<double>, 2> balanced_faces<2>(const Communicator&,
                                                              const ProcessorGrid<2>&,
                                                              const Particles<2>&,
                                                              std::span<const std::int64_t>,
                                                              double);
template std::array<std::vector<double>, 3> balanced_faces<3>(const Communicator&,
                                                              const ProcessorGrid<3>&,
                                                              const Particles<3>&,
                                                              std::span<const std::int64_t>,
                                                              double);

}  // namespace macromd
