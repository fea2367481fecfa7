#pragma once
// The bond-orientational (hexatic) order of a 2D configuration, the usual test of whether a 2D
// crystal has melted (Halperin-Nelson; e.g. Bernard & Krauth, PRL 107, 155704 (2011)):
//   psi6_j = (1 / n_j) sum_{k in N(j)} exp(6 i theta_jk),
// over the n_j neighbours k of particle j closer than r_max (theta_jk the angle of r_k - r_j),
// and the order is |<psi6_j>| over the particles selected. A perfect hex crystal gives 1 (every
// theta_jk a multiple of 60 degrees); a crystal with thermal vibration a little less; a liquid,
// whose local hexagons are oriented at random, close to 0 (about 1/sqrt(N) for N particles).
// Dimensionless. Periodic axes use the nearest image.
#include <array>
#include <span>

namespace macromd {

struct HexaticInput {
  std::span<const double> x, y;      // positions, sigma
  std::span<const char> selected;    // per particle: counted in the average (empty: all)
  std::array<double, 2> lo{}, hi{};  // the box
  std::array<bool, 2> periodic{};    // per axis
  double r_max = 1.5;                // neighbour distance, sigma (first shell of the crystal)
};

struct HexaticOrder {
  double global = 0.0;  // |mean of psi6_j|: long-range orientational order
  double local = 0.0;   // mean of |psi6_j|: local hexagons, whatever their orientation
  std::size_t counted = 0;
};

[[nodiscard]] HexaticOrder hexatic_order(const HexaticInput& input);

}  // namespace macromd
