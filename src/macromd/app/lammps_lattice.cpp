#include "macromd/app/lammps_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace macromd {

std::optional<LammpsLattice> make_lammps_lattice(const std::string& style, double density,
                                                 int dimension) {
  LammpsLattice l;
  l.style = style;
  l.cell = {{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  if (style == "sc" || style == "sq") {
    l.basis = {{0.0, 0.0, 0.0}};
  } else if (style == "sq2") {
    l.basis = {{0.0, 0.0, 0.0}, {0.5, 0.5, 0.0}};
  } else if (style == "hex") {
    l.cell[1][1] = std::sqrt(3.0);
    l.basis = {{0.0, 0.0, 0.0}, {0.5, 0.5, 0.0}};
  } else if (style == "bcc") {
    l.basis = {{0.0, 0.0, 0.0}, {0.5, 0.5, 0.5}};
  } else if (style == "fcc") {
    l.basis = {{0.0, 0.0, 0.0}, {0.5, 0.5, 0.0}, {0.5, 0.0, 0.5}, {0.0, 0.5, 0.5}};
  } else {
    return std::nullopt;
  }
  const auto& [a1, a2, a3] = l.cell;
  const std::array<double, 3> cross = {a2[1] * a3[2] - a2[2] * a3[1], a2[2] * a3[0] - a2[0] * a3[2],
                                       a2[0] * a3[1] - a2[1] * a3[0]};
  const double volume = std::fabs(a1[0] * cross[0] + a1[1] * cross[1] + a1[2] * cross[2]);
  l.constant = std::pow(static_cast<double>(l.basis.size()) / volume / density, 1.0 / dimension);
  for (int d = 0; d < 3; ++d) {
    double lo = 0.0, hi = 0.0;  // the unit cell's extent: its corners 0/1 along a1, a2, a3
    for (int corner = 0; corner < 8; ++corner) {
      double x = 0.0;
      for (int v = 0; v < 3; ++v)
        if (corner & (1 << v)) x += l.cell[v][d];
      lo = std::min(lo, x * l.constant);
      hi = std::max(hi, x * l.constant);
    }
    l.spacing[d] = hi - lo;
  }
  return l;
}

std::vector<std::array<double, 3>> lammps_lattice_points(const LammpsLattice& lattice,
                                                         const std::array<double, 3>& box_lo,
                                                         const std::array<double, 3>& box_hi,
                                                         const std::array<bool, 3>& periodic,
                                                         const LammpsBlock* region) {
  std::array<double, 3> sub_lo = box_lo, sub_hi = box_hi;
  std::array<int, 3> first{}, last{};
  for (int d = 0; d < 3; ++d) {
    const double epsilon = (box_hi[d] - box_lo[d]) * 1e-6;
    if (periodic[d]) {
      sub_lo[d] -= epsilon;
      sub_hi[d] -= 2.0 * epsilon;
    }
    // Cells enough to cover the box (the shape of the cell along d is at most its spacing).
    first[d] = static_cast<int>(std::floor(box_lo[d] / lattice.spacing[d])) - 2;
    last[d] = static_cast<int>(std::ceil(box_hi[d] / lattice.spacing[d])) + 2;
  }
  // lattice2box: x1 = A X, scaled by a (the rotation of the default orientation is the identity).
  const auto to_box = [&](const std::array<double, 3>& X) {
    std::array<double, 3> x{};
    for (int d = 0; d < 3; ++d) {
      x[d] = lattice.cell[0][d] * X[0] + lattice.cell[1][d] * X[1] + lattice.cell[2][d] * X[2];
      x[d] *= lattice.constant;
    }
    return x;
  };
  std::vector<std::array<double, 3>> out;
  for (int k = first[2]; k <= last[2]; ++k)
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i)
        for (const auto& b : lattice.basis) {
          const std::array<double, 3> x = to_box({i + b[0], j + b[1], k + b[2]});
          if (region && !region->contains(x)) continue;
          bool inside = true;
          for (int d = 0; d < 3; ++d) inside = inside && x[d] >= sub_lo[d] && x[d] < sub_hi[d];
          if (inside) out.push_back(x);
        }
  return out;
}

}  // namespace macromd
