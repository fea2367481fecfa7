#include "macromd/scene/lattice.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

// Basis positions in units of the cell edges.
std::vector<std::array<double, 3>> basis(LatticeKind kind) {
  switch (kind) {
    case LatticeKind::kSquare:
    case LatticeKind::kSimpleCubic:
      return {{0, 0, 0}};
    case LatticeKind::kHex:
      return {{0, 0, 0}, {0.5, 0.5, 0}};
    case LatticeKind::kBcc:
      return {{0, 0, 0}, {0.5, 0.5, 0.5}};
    case LatticeKind::kFcc:
      return {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  }
  return {};
}

bool exists_in(LatticeKind kind, int dim) {
  const bool planar = kind == LatticeKind::kSquare || kind == LatticeKind::kHex;
  return planar == (dim == 2);
}

}  // namespace

std::string_view to_string(LatticeKind kind) {
  switch (kind) {
    case LatticeKind::kSquare:
      return "square";
    case LatticeKind::kHex:
      return "hex";
    case LatticeKind::kSimpleCubic:
      return "sc";
    case LatticeKind::kBcc:
      return "bcc";
    case LatticeKind::kFcc:
      return "fcc";
  }
  return "?";
}

int basis_size(LatticeKind kind) { return static_cast<int>(basis(kind).size()); }

template <int D>
Lattice<D> Lattice<D>::with_density(LatticeKind kind, double density) {
  if (!exists_in(kind, D))
    throw InputError(fmt::format("lattice '{}' does not exist in {}D", to_string(kind), D), {},
                     D == 2 ? "use hex or square" : "use fcc, bcc or sc");
  if (!(density > 0.0) || !std::isfinite(density))
    throw InputError(fmt::format("lattice density must be positive, got {}", density));
  Lattice l;
  l.kind = kind;
  // Cell volume = basis / density; the hex cell is a x a sqrt3.
  const double volume = basis_size(kind) / density;
  l.a = kind == LatticeKind::kHex ? std::sqrt(volume / std::sqrt(3.0)) : std::pow(volume, 1.0 / D);
  return l;
}

template <int D>
Vec<D> Lattice<D>::cell() const {
  Vec<D> c;
  for (int d = 0; d < D; ++d) c[d] = a;
  if (kind == LatticeKind::kHex) c[rows_along_y ? 0 : 1] = a * std::sqrt(3.0);
  return c;
}

template <int D>
double Lattice<D>::density() const {
  const Vec<D> c = cell();
  double v = 1.0;
  for (int d = 0; d < D; ++d) v *= c[d];
  return basis_size(kind) / v;
}

template <int D>
std::vector<Vec<D>> Lattice<D>::points(const Vec<D>& lo, const Vec<D>& hi,
                                       const Vec<D>& origin) const {
  const Vec<D> c = cell();
  std::array<long, D> first, last;
  for (int d = 0; d < D; ++d) {
    first[d] = static_cast<long>(std::floor((lo[d] - origin[d]) / c[d])) - 1;
    last[d] = static_cast<long>(std::ceil((hi[d] - origin[d]) / c[d])) + 1;
  }
  const auto b = basis(kind);
  std::vector<Vec<D>> out;
  std::array<long, D> k = first;
  while (true) {
    for (const auto& offset : b) {
      Vec<D> p;
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        p[d] = origin[d] + (static_cast<double>(k[d]) + offset[d]) * c[d];
        // A tiny tolerance keeps points that round-off puts a hair below lo, and drops those
        // a hair below hi that belong to the next periodic image.
        const double tol = 1e-9 * c[d];
        inside = inside && p[d] >= lo[d] - tol && p[d] < hi[d] - tol;
        p[d] = std::max(p[d], lo[d]);
      }
      if (inside) out.push_back(p);
    }
    // Odometer over the cell indices, lowest axis fastest.
    int d = 0;
    while (d < D && ++k[d] > last[d]) {
      k[d] = first[d];
      ++d;
    }
    if (d == D) break;
  }
  return out;
}

template struct Lattice<2>;
template struct Lattice<3>;

}  // namespace macromd
