#include "macromd/domain/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace macromd {

template <int D>
void CellGrid<D>::define(const Vec<D>& lo, const Vec<D>& hi, double min_cell) {
  lo_ = lo;
  std::size_t total = 1;
  for (int d = 0; d < D; ++d) {
    const double extent = hi[d] - lo[d];
    dims_[d] = std::max(1, static_cast<int>(std::floor(extent / min_cell)));
    inv_size_[d] = dims_[d] / extent;
    total *= static_cast<std::size_t>(dims_[d]);
  }
  cell_start_.assign(total + 1, 0);
}

template <int D>
void CellGrid<D>::define_for(const Box<D>& box, double range) {
  Vec<D> lo = box.lo, hi = box.hi;
  for (int d = 0; d < D; ++d) {
    if (!box.periodic(d)) continue;
    lo[d] -= range;
    hi[d] += range;
  }
  define(lo, hi, range);
}

template <int D>
std::size_t CellGrid<D>::cell_of(const Vec<D>& r) const {
  std::array<int, D> c;
  for (int d = 0; d < D; ++d) {
    const int k = static_cast<int>(std::floor((r[d] - lo_[d]) * inv_size_[d]));
    c[d] = std::clamp(k, 0, dims_[d] - 1);
  }
  return index_of(c);
}

template <int D>
std::array<int, D> CellGrid<D>::coords_of(std::size_t cell) const {
  std::array<int, D> c;
  for (int d = 0; d < D; ++d) {
    c[d] = static_cast<int>(cell % dims_[d]);
    cell /= dims_[d];
  }
  return c;
}

template <int D>
std::size_t CellGrid<D>::index_of(const std::array<int, D>& c) const {
  std::size_t k = 0;
  for (int d = D - 1; d >= 0; --d) k = k * dims_[d] + c[d];
  return k;
}

template <int D>
void CellGrid<D>::bin(const std::array<std::vector<double>, D>& x, std::size_t n) {
  // The domain's sort bins the owned particles, the neighbour list all of them: room for the
  // larger without the doubling of a plain resize.
  for (auto* column : {&cell_index_, &members_})
    if (column->capacity() < n) column->reserve(n + n / 16);
  cell_index_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = x[d][i];
    cell_index_[i] = static_cast<std::uint32_t>(cell_of(r));
  }
  // Counting sort, serial so that members stay in increasing index order.
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_index_[i] + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  members_.resize(n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    members_[fill[cell_index_[i]]++] = static_cast<std::uint32_t>(i);
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace macromd
