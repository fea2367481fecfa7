#pragma once
// A harmonic spring with a dashpot between two particles, named by their global ids (indices
// change at every neighbour-list rebuild, ids never do). The force on a, with r = r_a - r_b
// (nearest periodic copy), r = |r|, u = r / r:
//   F_a = -k (r - r0) u - c ((v_a - v_b) . u) u = -F_b,      E = 1/2 k (r - r0)^2,
// k in epsilon / sigma^2, c in m / tau, r0 in sigma. A bond whose strain (r - r0) / r0 exceeds
// break_strain breaks for good: it is marked `broken` and exerts nothing from then on.
#include <cstdint>
#include <limits>

namespace macromd {

struct Bond {
  std::int64_t a = 0, b = 0;  // particle ids
  double rest_length = 1.0;   // r0, sigma
  double stiffness = 1.0;     // k, epsilon / sigma^2
  double damping = 0.0;       // c, m / tau (dashpot on the relative velocity along the bond)
  double break_strain = std::numeric_limits<double>::infinity();  // never, unless set
  bool exclude_lj = true;  // the bonded pair does not also interact by Lennard-Jones
  bool broken = false;
};

}  // namespace macromd
