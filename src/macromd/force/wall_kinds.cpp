#include "macromd/force/wall_kinds.hpp"

#include <array>
#include <numbers>

namespace macromd {
namespace {

// Each law: force along the normal (positive away from the plane) and unshifted energy at
// distance r > 0, reduced units. The force is -dE/dr (tests/force/wall_force_test.cpp checks it
// by finite differences for every kind).

// 9/3: the wall of a 3D half-space of LJ 12/6 particles (LAMMPS fix wall/lj93).
//   E = eps [2/15 (s/r)^9 - (s/r)^3],  F = eps [6/5 (s/r)^9 - 3 (s/r)^3] / r
WallTerm lj93(double epsilon, double sigma, double /*cutoff*/, double r) {
  const double s = sigma / r;
  const double s3 = s * s * s, s9 = s3 * s3 * s3;
  return {epsilon * (1.2 * s9 - 3.0 * s3) / r, epsilon * (2.0 / 15.0 * s9 - s3)};
}

// 10/4: the wall of one layer of LJ particles, the usual choice in 2D (the 10/4 part of LAMMPS
// fix wall/lj1043).
//   E = 2 pi eps [2/5 (s/r)^10 - (s/r)^4],  F = 8 pi eps [(s/r)^10 - (s/r)^4] / r
WallTerm lj104(double epsilon, double sigma, double /*cutoff*/, double r) {
  const double s = sigma / r;
  const double s2 = s * s, s4 = s2 * s2, s10 = s4 * s4 * s2;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return {kTwoPi * epsilon * 4.0 * (s10 - s4) / r, kTwoPi * epsilon * (0.4 * s10 - s4)};
}

// 12/6: a particle's own LJ potential with the plane (LAMMPS fix wall/lj126).
//   E = 4 eps [(s/r)^12 - (s/r)^6],  F = 24 eps [2 (s/r)^12 - (s/r)^6] / r
WallTerm lj126(double epsilon, double sigma, double /*cutoff*/, double r) {
  const double s = sigma / r;
  const double s2 = s * s, s6 = s2 * s2 * s2, s12 = s6 * s6;
  return {24.0 * epsilon * (2.0 * s12 - s6) / r, 4.0 * epsilon * (s12 - s6)};
}

// A spring that only pushes, zero at the cutoff (LAMMPS fix wall/harmonic; sigma unused):
//   E = eps (r - rc)^2,  F = 2 eps (rc - r)
WallTerm harmonic(double epsilon, double /*sigma*/, double cutoff, double r) {
  const double stretch = cutoff - r;
  return {2.0 * epsilon * stretch, epsilon * stretch * stretch};
}

// The registration: one entry per kind.
constexpr std::array kWallKinds = {
    WallKindSpec{"lj93", "E = eps [2/15 (sigma/r)^9 - (sigma/r)^3] - E(cutoff)", "wall/lj93", lj93,
                 true, true},
    WallKindSpec{"lj104", "E = 2 pi eps [2/5 (sigma/r)^10 - (sigma/r)^4] - E(cutoff)", "", lj104,
                 true, true},
    WallKindSpec{"lj126", "E = 4 eps [(sigma/r)^12 - (sigma/r)^6] - E(cutoff)", "wall/lj126", lj126,
                 true, true},
    WallKindSpec{"harmonic", "E = eps (r - cutoff)^2", "wall/harmonic", harmonic, false, false},
    WallKindSpec{"reflecting", "none", "", nullptr, false, false},
};

}  // namespace

bool WallKindSpec::takes(std::string_view parameter) const {
  if (reflects()) return false;
  return parameter == "epsilon" || parameter == "cutoff" || (parameter == "sigma" && has_sigma);
}

std::span<const WallKindSpec> wall_kinds() { return kWallKinds; }

const WallKindSpec* find_wall_kind(std::string_view name) {
  for (const WallKindSpec& kind : kWallKinds)
    if (kind.name == name) return &kind;
  return nullptr;
}

std::vector<std::string> wall_kind_names() {
  std::vector<std::string> names;
  for (const WallKindSpec& kind : kWallKinds) names.emplace_back(kind.name);
  return names;
}

const WallKindSpec* wall_kind_of_lammps_fix(std::string_view fix_style) {
  for (const WallKindSpec& kind : kWallKinds)
    if (!kind.lammps_fix.empty() && kind.lammps_fix == fix_style) return &kind;
  return nullptr;
}

}  // namespace macromd
