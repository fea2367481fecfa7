#include "macromd/observe/contacts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "macromd/core/error.hpp"
#include "macromd/domain/cell_grid.hpp"

namespace macromd {
namespace {

[[nodiscard]] double largest_sigma(const PairTable& pairs) {
  double s = 0.0;
  for (int a = 0; a < pairs.size(); ++a)
    for (int b = 0; b < pairs.size(); ++b) s = std::max(s, pairs(a, b).sigma);
  return s;
}

// The distinct cells next to (and including) cell coordinate c along one axis: wrapped on a
// periodic axis, clipped otherwise, without repeats when the axis has fewer than three cells.
[[nodiscard]] std::vector<int> adjacent(int c, int cells, bool periodic) {
  std::vector<int> out;
  for (int k = c - 1; k <= c + 1; ++k) {
    int w = k;
    if (periodic) w = (k + cells) % cells;
    if (w < 0 || w >= cells) continue;
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

}  // namespace

template <int D>
void validate_contact_distance(const Box<D>& box, const PairTable& pairs, double factor) {
  const double reach = factor * largest_sigma(pairs);
  if (!(factor > 0.0) || !std::isfinite(factor))
    throw InputError(fmt::format("contact distance must be > 0 (pair sigma), got {}", factor));
  for (int d = 0; d < D; ++d)
    if (box.periodic(d) && !(reach < 0.5 * box.length(d)))
      throw InputError(
          fmt::format("contact distance {} sigma is not shorter than half the periodic box "
                      "along {} ({})",
                      reach, kAxisName[d], 0.5 * box.length(d)),
          {}, "make the contact distance shorter or the box larger");
}

template <int D>
ContactList find_contacts(const System<D>& system, double factor) {
  const Particles<D>& p = system.particles;
  const Box<D>& box = system.box;
  const std::size_t n = p.n_local();
  const double reach = factor * largest_sigma(system.pairs);
  const int n_species = system.pairs.size();
  std::vector<double> limit2(static_cast<std::size_t>(n_species * n_species));
  for (int a = 0; a < n_species; ++a)
    for (int b = 0; b < n_species; ++b) {
      const double r = factor * system.pairs(a, b).sigma;
      limit2[static_cast<std::size_t>(a * n_species + b)] = r * r;
    }

  CellGrid<D> grid;
  grid.define(box.lo, box.hi, reach);
  grid.bin(p.x, n);

  ContactList out;
  out.start.assign(n + 1, 0);
  std::vector<std::uint32_t> row;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const std::array<int, D> c = grid.coords_of(grid.cell_index()[i]);
    std::array<std::vector<int>, D> around;
    for (int d = 0; d < D; ++d) around[d] = adjacent(c[d], grid.cells_along(d), box.periodic(d));
    // Every combination of one adjacent cell per axis.
    std::array<std::size_t, D> pick{};
    while (true) {
      std::array<int, D> cell;
      for (int d = 0; d < D; ++d) cell[d] = around[d][pick[d]];
      for (const std::uint32_t j : grid.members(grid.index_of(cell))) {
        if (j == i) continue;
        double r2 = 0.0;
        for (int d = 0; d < D; ++d) {
          double dx = p.x[d][i] - p.x[d][j];
          if (box.periodic(d)) dx -= box.length(d) * std::round(dx / box.length(d));
          r2 += dx * dx;
        }
        if (r2 < limit2[static_cast<std::size_t>(p.species[i] * n_species + p.species[j])])
          row.push_back(j);
      }
      int d = 0;
      while (d < D && ++pick[d] == around[d].size()) pick[d++] = 0;
      if (d == D) break;
    }
    std::sort(row.begin(), row.end());
    out.partner.insert(out.partner.end(), row.begin(), row.end());
    out.start[i + 1] = static_cast<std::uint32_t>(out.partner.size());
  }
  return out;
}

template void validate_contact_distance<2>(const Box<2>&, const PairTable&, double);
template void validate_contact_distance<3>(const Box<3>&, const PairTable&, double);
template ContactList find_contacts(const System<2>&, double);
template ContactList find_contacts(const System<3>&, double);

}  // namespace macromd
