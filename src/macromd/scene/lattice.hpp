#pragma once
// Crystal lattices that fill bodies, defined as in LAMMPS's `lattice` command so that the same
// density gives the same points:
//   2D square (1 atom per a x a cell), hex (2 per a x a sqrt3 cell, rho = 2 / (sqrt3 a^2));
//   3D simple cubic (1 per a^3), bcc (2), fcc (4 per a^3, rho = 4 / a^3).
#include <string_view>
#include <vector>

#include "macromd/core/vec.hpp"

namespace macromd {

enum class LatticeKind { kSquare, kHex, kSimpleCubic, kBcc, kFcc };

[[nodiscard]] std::string_view to_string(LatticeKind kind);
// Points per unit cell.
[[nodiscard]] int basis_size(LatticeKind kind);

template <int D>
struct Lattice {
  LatticeKind kind = D == 2 ? LatticeKind::kHex : LatticeKind::kFcc;
  double a = 1.0;  // lattice constant (the x edge of the unit cell; the y edge with rows_along_y)
  // Hex only: the close-packed rows run along y (the lattice turned by 90 degrees: its
  // cleavage planes at 90 and +-30 degrees instead of 0 and +-60).
  bool rows_along_y = false;

  // The lattice of `kind` whose number density is `density`; throws InputError if the kind
  // does not exist in D dimensions or the density is not positive.
  [[nodiscard]] static Lattice with_density(LatticeKind kind, double density);
  [[nodiscard]] Vec<D> cell() const;  // unit cell edges
  [[nodiscard]] double density() const;
  // Every lattice point p = origin + (cell index + basis) * cell with lo <= p < hi.
  [[nodiscard]] std::vector<Vec<D>> points(const Vec<D>& lo, const Vec<D>& hi,
                                           const Vec<D>& origin) const;
};

}  // namespace macromd
