#include "macromd/analysis/lattice_elasticity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "macromd/force/lennard_jones.hpp"

namespace macromd {
namespace {

// Sums over the neighbours of one lattice point within the cutoff: phi'(r) r and the Born
// terms (phi'' - phi'/r) x_i x_j x_k x_l / r^2 for the three independent components.
struct Sums {
  int neighbors = 0;
  double virial = 0.0;  // sum phi'(r) r
  double xxxx = 0.0, xxyy = 0.0, xyxy = 0.0;
};

template <int D>
Sums lattice_sums(LatticeKind kind, double spacing, const PairParams& pair) {
  Lattice<D> lattice;
  lattice.kind = kind;
  // macromd's cells: hex a x a sqrt3 with nearest neighbours a apart; fcc cube edge a sqrt2.
  lattice.a = kind == LatticeKind::kFcc ? spacing * std::sqrt(2.0) : spacing;
  Vec<D> lo, hi, origin;
  const double reach = pair.cutoff + 2.0 * lattice.a;
  for (int d = 0; d < D; ++d) {
    lo[d] = -reach;
    hi[d] = reach;
    origin[d] = 0.0;
  }
  const double rc2 = pair.cutoff * pair.cutoff, s2 = pair.sigma * pair.sigma;
  Sums sums;
  for (const Vec<D>& x : lattice.points(lo, hi, origin)) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += x[d] * x[d];
    if (r2 < 1e-12 * s2 || r2 >= rc2) continue;  // itself; beyond the cutoff
    const double r = std::sqrt(r2);
    const double q6 = s2 * s2 * s2 / (r2 * r2 * r2), q12 = q6 * q6;
    // phi = 4 eps (q12 - q6): phi' = -24 eps (2 q12 - q6) / r, phi'' = 24 eps (26 q12 - 7 q6)/r^2
    const double d1 = -24.0 * pair.epsilon * (2.0 * q12 - q6) / r;
    const double d2 = 24.0 * pair.epsilon * (26.0 * q12 - 7.0 * q6) / r2;
    const double born = (d2 - d1 / r) / r2;
    ++sums.neighbors;
    sums.virial += d1 * r;
    sums.xxxx += born * x[0] * x[0] * x[0] * x[0];
    sums.xxyy += born * x[0] * x[0] * x[1] * x[1];
    sums.xyxy += born * x[0] * x[1] * x[0] * x[1];
  }
  return sums;
}

int dimension_of(LatticeKind kind) {
  if (kind == LatticeKind::kHex) return 2;
  if (kind == LatticeKind::kFcc) return 3;
  throw std::invalid_argument(
      fmt::format("elastic constants are computed for hex (2D) and fcc (3D) lattices, not {}",
                  to_string(kind)));
}

double volume_per_particle(LatticeKind kind, double spacing) {
  // hex: sqrt3/2 a^2; fcc: a^3 / sqrt2 (cube of edge a sqrt2 holds 4)
  return kind == LatticeKind::kHex ? std::sqrt(3.0) / 2.0 * spacing * spacing
                                   : spacing * spacing * spacing / std::sqrt(2.0);
}

Sums sums_for(LatticeKind kind, double spacing, const PairParams& pair) {
  if (pair.potential != LennardJones::kName)
    throw std::invalid_argument(
        fmt::format("the lattice sums are those of Lennard-Jones 12/6; potential '{}' has none",
                    pair.potential));
  return dimension_of(kind) == 2 ? lattice_sums<2>(kind, spacing, pair)
                                 : lattice_sums<3>(kind, spacing, pair);
}

}  // namespace

double LatticeElasticity::sound_speed() const { return std::sqrt(c11 * volume / mass); }

double LatticeElasticity::youngs_modulus() const {
  if (kind == LatticeKind::kHex) return (c11 * c11 - c12 * c12) / c11;
  return (c11 - c12) * (c11 + 2.0 * c12) / (c11 + c12);
}

double LatticeElasticity::bulk_modulus() const {
  return kind == LatticeKind::kHex ? (c11 + c12) / 2.0 : (c11 + 2.0 * c12) / 3.0;
}

LatticeElasticity lattice_elasticity(LatticeKind kind, double spacing, const PairParams& pair,
                                     double mass) {
  const int dim = dimension_of(kind);
  const Sums s = sums_for(kind, spacing, pair);
  LatticeElasticity e;
  e.kind = kind;
  e.spacing = spacing;
  e.volume = volume_per_particle(kind, spacing);
  e.neighbors = s.neighbors;
  e.pressure = -s.virial / (2.0 * e.volume * dim);
  e.c11 = s.xxxx / (2.0 * e.volume);
  e.c12 = s.xxyy / (2.0 * e.volume);
  e.c44 = s.xyxy / (2.0 * e.volume);
  e.mass = mass;
  return e;
}

double zero_pressure_spacing(LatticeKind kind, const PairParams& pair) {
  const auto pressure = [&](double a) {
    return -sums_for(kind, a * pair.sigma, pair).virial;  // the sign of the pressure
  };
  double lo = 0.9, hi = 1.5;
  if (!(pressure(lo) > 0.0 && pressure(hi) < 0.0))
    throw std::invalid_argument(
        fmt::format("the {} lattice has no zero-pressure spacing between {} and {} sigma for "
                    "cutoff {}",
                    to_string(kind), lo, hi, pair.cutoff));
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pressure(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * pair.sigma;
}

}  // namespace macromd
