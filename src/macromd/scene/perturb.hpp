#pragma once
// A round-off-sized change of the initial condition (`simulation.perturb`, paper Fig. 3: "the
// same physical conditions on two machines give entirely different transients"): every owned
// particle moves by u_a delta along each axis a, with u_a uniform in [-1, 1) drawn from the
// counter-based generator keyed by (seed, particle id, purpose), so the displacement of a
// particle does not depend on the order, the threads or the ranks. A particle moved out of the
// box through a face comes back as the boundary rule would bring it: through the opposite face
// of a periodic axis, mirrored at any other face (a lattice row on a face stays inside).
#include <cstdint>

#include "macromd/core/box.hpp"
#include "macromd/core/particles.hpp"
#include "macromd/core/random.hpp"

namespace macromd {

template <int D>
void perturb_positions(Particles<D>& particles, const Box<D>& box, double delta,
                       std::uint64_t seed) {
  const CounterRandom random(seed);
  for (std::size_t i = 0; i < particles.n_local(); ++i) {
    const auto u = random.uniform(static_cast<std::uint64_t>(particles.id[i]), 0,
                                  RandomPurpose::kPerturbation);
    for (int a = 0; a < D; ++a) {
      double& x = particles.x[a][i];
      x += delta * (2.0 * u[a] - 1.0);
      if (x >= box.lo[a] && x < box.hi[a]) continue;
      if (box.periodic(a)) {
        x += x < box.lo[a] ? box.length(a) : -box.length(a);
      } else {
        x = x < box.lo[a] ? 2.0 * box.lo[a] - x : 2.0 * box.hi[a] - x;
      }
    }
  }
}

}  // namespace macromd
