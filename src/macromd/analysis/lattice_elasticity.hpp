#pragma once
// Elastic constants of a perfect Lennard-Jones crystal at rest (T = 0), from lattice sums over
// the neighbours within the cutoff: what `[units]` matches a real material's sound speed or
// Young's modulus to (docs/units.md derives and lists them).
//
// For a Bravais lattice of pair potential phi(r) (the engine's 12/6, truncated at rc; the
// energy shift changes no derivative), volume Omega per particle (area in 2D) and neighbour
// vectors x, the static stress and the Born elastic constants are
//   sigma_ij  = 1/(2 Omega) sum_x phi'(r) x_i x_j / r
//   C_ijkl    = 1/(2 Omega) sum_x (phi''(r) - phi'(r)/r) x_i x_j x_k x_l / r^2
// (second derivatives of the energy density with respect to the Lagrangian strain). At zero
// stress they are the constants of small waves and small static strains. Pair potentials obey
// the Cauchy relation C12 = C44.
//   hex (2D):  isotropic in the plane; longitudinal sound speed c = sqrt(C11 / rho) in every
//              direction, 2D Young's modulus E = (C11^2 - C12^2) / C11 (= 8 C11 / 9 when
//              C11 = 3 C12, as nearest-neighbour springs give);
//   fcc (3D):  cubic; along a cube axis (x, as macromd builds fcc), c = sqrt(C11 / rho) and
//              E[100] = (C11 - C12)(C11 + 2 C12) / (C11 + C12).
// Moduli are in epsilon / sigma^D, speeds in sigma / tau for the given particle mass.
#include "macromd/core/species.hpp"
#include "macromd/scene/lattice.hpp"

namespace macromd {

struct LatticeElasticity {
  LatticeKind kind = LatticeKind::kHex;
  double spacing = 0.0;                    // nearest-neighbour distance
  double volume = 0.0;                     // per particle (area in 2D)
  int neighbors = 0;                       // within the cutoff
  double pressure = 0.0;                   // static, -trace(stress) / D
  double c11 = 0.0, c12 = 0.0, c44 = 0.0;  // 2D: c44 is C66 (xy, xy)
  double mass = 1.0;                       // particle mass used for the speed

  [[nodiscard]] double sound_speed() const;     // longitudinal, along x
  [[nodiscard]] double youngs_modulus() const;  // 2D in-plane; 3D along x = [100]
  [[nodiscard]] double bulk_modulus() const;    // (C11 + C12) / 2 in 2D, (C11 + 2 C12) / 3 in 3D
};

// The constants of the `kind` lattice (hex or fcc; std::invalid_argument otherwise) at
// nearest-neighbour distance `spacing`, for pair parameters `pair` and particle mass `mass`.
[[nodiscard]] LatticeElasticity lattice_elasticity(LatticeKind kind, double spacing,
                                                   const PairParams& pair, double mass);

// The nearest-neighbour distance at which the static pressure of the lattice is zero (about
// 1.11 sigma for hex and 1.09 sigma for fcc at rc = 2.5 sigma); found by bisection between
// 0.9 and 1.5 sigma. std::invalid_argument if the pressure does not change sign there.
[[nodiscard]] double zero_pressure_spacing(LatticeKind kind, const PairParams& pair);

}  // namespace macromd
