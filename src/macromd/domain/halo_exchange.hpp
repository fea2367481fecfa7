#pragma once
// The halo step: ghost copies of the particles that pairs across the domain's faces need. A
// rebuild makes them anew (build, after the domain step has wrapped and sorted the owned
// particles); every other step moves them with their sources (update), as LAMMPS's forward
// communication does. Today the only faces are periodic ones (PeriodicHalo); a domain
// decomposition over MPI ranks is another implementation of the same two calls, whose ghosts
// come from neighbouring ranks. One virtual call per pass over the ghosts.
#include <cstddef>

#include "macromd/core/box.hpp"
#include "macromd/core/particles.hpp"

namespace macromd {

template <int D>
class HaloExchange {
 public:
  virtual ~HaloExchange() = default;
  // Replaces all ghosts by copies of the particles within `width` of a face, placed where the
  // far side sees them.
  virtual void build(Particles<D>& particles, const Box<D>& box, double width) = 0;
  // Moves the ghosts to their sources' current positions and velocities.
  virtual void update(Particles<D>& particles) const = 0;
  // Ghosts made by the last build.
  [[nodiscard]] virtual std::size_t size() const = 0;
};

}  // namespace macromd
