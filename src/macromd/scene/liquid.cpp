#include "macromd/scene/liquid.hpp"

#include "macromd/scene/velocities.hpp"

namespace macromd {

template <int D>
System<D> make_lattice_liquid(const LiquidSpec& spec) {
  const auto lattice =
      Lattice<D>::with_density(D == 2 ? LatticeKind::kHex : LatticeKind::kFcc, spec.density);
  System<D> system;
  const Vec<D> cell = lattice.cell();
  for (int d = 0; d < D; ++d) {
    system.box.lo[d] = 0.0;
    system.box.hi[d] = spec.cells * cell[d];
    system.box.boundary[d] = Boundary::kPeriodic;
  }
  system.pairs = PairTable({Species{"lj", 1.0, 1.0, 1.0}}, spec.cutoff);
  std::int64_t id = 1;
  for (const Vec<D>& r : lattice.points(system.box.lo, system.box.hi, system.box.lo))
    system.particles.add(r, Vec<D>{}, 0, id++);
  assign_temperature(system, spec.temperature, spec.seed);
  return system;
}

template System<2> make_lattice_liquid<2>(const LiquidSpec&);
template System<3> make_lattice_liquid<3>(const LiquidSpec&);

}  // namespace macromd
