#include "macromd/analysis/hexatic_order.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace macromd {

HexaticOrder hexatic_order(const HexaticInput& in) {
  const std::size_t n = in.x.size();
  // Cells of at least r_max: the neighbours of a particle are in its cell and the 8 around it.
  std::array<int, 2> cells{};
  std::array<double, 2> size{};
  for (int a = 0; a < 2; ++a) {
    const double length = in.hi[a] - in.lo[a];
    cells[a] = std::max(1, static_cast<int>(std::floor(length / in.r_max)));
    size[a] = length / cells[a];
  }
  const auto coordinate = [&](std::size_t i, int a) { return a == 0 ? in.x[i] : in.y[i]; };
  const auto cell_of = [&](std::size_t i, int a) {
    const int c = static_cast<int>(std::floor((coordinate(i, a) - in.lo[a]) / size[a]));
    return std::clamp(c, 0, cells[a] - 1);
  };
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(cells[0] * cells[1]));
  for (std::size_t i = 0; i < n; ++i)
    members[static_cast<std::size_t>(cell_of(i, 1) * cells[0] + cell_of(i, 0))].push_back(i);

  const double r2_max = in.r_max * in.r_max;
  std::complex<double> sum = 0.0;
  double sum_abs = 0.0;
  std::size_t counted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!in.selected.empty() && !in.selected[i]) continue;
    std::complex<double> psi = 0.0;
    int neighbours = 0;
    const int cx = cell_of(i, 0), cy = cell_of(i, 1);
    // The cell and its 8 neighbours, wrapped on periodic axes, each once (with fewer than 3
    // cells along an axis the wrapped ones repeat).
    std::vector<int> around;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int c[2] = {cx + dx, cy + dy};
        bool outside = false;
        for (int a = 0; a < 2; ++a) {
          if (c[a] >= 0 && c[a] < cells[a]) continue;
          if (!in.periodic[a]) outside = true;
          c[a] = (c[a] + cells[a]) % cells[a];
        }
        if (!outside) around.push_back(c[1] * cells[0] + c[0]);
      }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for (const int cell : around) {
      for (const std::size_t j : members[static_cast<std::size_t>(cell)]) {
        if (j == i) continue;
        double d[2] = {in.x[j] - in.x[i], in.y[j] - in.y[i]};
        for (int a = 0; a < 2; ++a)
          if (in.periodic[a]) {
            const double length = in.hi[a] - in.lo[a];
            d[a] -= length * std::round(d[a] / length);
          }
        if (d[0] * d[0] + d[1] * d[1] >= r2_max) continue;
        psi += std::polar(1.0, 6.0 * std::atan2(d[1], d[0]));
        ++neighbours;
      }
    }
    if (neighbours > 0) psi /= static_cast<double>(neighbours);
    sum += psi;
    sum_abs += std::abs(psi);
    ++counted;
  }
  HexaticOrder out;
  out.counted = counted;
  if (counted > 0) {
    out.global = std::abs(sum) / static_cast<double>(counted);
    out.local = sum_abs / static_cast<double>(counted);
  }
  return out;
}

}  // namespace macromd
