#pragma once
// LAMMPS's `lattice`, `region block` and `create_atoms` for `macromd from-lammps`: the lattice
// points LAMMPS would create, in the order it creates them (so that ids 1, 2, ... match a serial
// LAMMPS run), at the positions it computes (lattice.cpp's lattice2box with the default
// orientation and origin).
//
// Lattice constant in lj units (LAMMPS `lattice STYLE RHO`): a = (nbasis / (V rho))^(1/dim),
// with V = |a1 . (a2 x a3)| of the unit cell's primitive vectors; a point of cell (i, j, k) and
// basis b is x = a (A (i + b1, j + b2, k + b3)), A the matrix of columns a1 a2 a3. Spacings
// (region units lattice) are a times the unit cell's extent along each axis.
//
// create_atoms keeps a point inside the region (block: lo <= x <= hi on every axis) and inside
// the box as LAMMPS's single processor sees it: [lo, hi) along every axis, with periodic axes
// shrunk by epsilon = 1e-6 L at lo and 2 epsilon at hi, so that of two images on a periodic face
// only the lower is created.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace macromd {

struct LammpsLattice {
  std::string style;      // sc, bcc, fcc (3D); sq, sq2, hex (2D); "none" before a lattice command
  double constant = 1.0;  // a
  std::array<std::array<double, 3>, 3> cell{};   // a1, a2, a3 (in units of a)
  std::vector<std::array<double, 3>> basis;      // in units of the primitive vectors
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  // xlattice, ylattice, zlattice
};

// The lattice of `lattice STYLE RHO` in a `dimension`-D run; nullopt for a style not known here.
[[nodiscard]] std::optional<LammpsLattice> make_lammps_lattice(const std::string& style,
                                                               double density, int dimension);

struct LammpsBlock {
  std::array<double, 3> lo{}, hi{};  // box units, inclusive
  [[nodiscard]] bool contains(const std::array<double, 3>& x) const {
    for (int d = 0; d < 3; ++d)
      if (!(x[d] >= lo[d] && x[d] <= hi[d])) return false;
    return true;
  }
};

// The points `create_atoms` makes on `lattice` in the box [box_lo, box_hi] (periodic per axis),
// inside `region` when given, in LAMMPS's order.
[[nodiscard]] std::vector<std::array<double, 3>> lammps_lattice_points(
    const LammpsLattice& lattice, const std::array<double, 3>& box_lo,
    const std::array<double, 3>& box_hi, const std::array<bool, 3>& periodic,
    const LammpsBlock* region);

}  // namespace macromd
