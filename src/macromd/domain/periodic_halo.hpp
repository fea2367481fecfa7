#pragma once
// Ghost (halo) particles for periodic boundaries (the halo step, domain/halo_exchange.hpp). Every
// owned particle within `width` of a periodic face gets a copy shifted by one box length to the
// other side; copies of copies make the edge and corner images. Pair loops then see periodic
// neighbours as ordinary particles, with no minimum-image arithmetic, which is the path MPI halo
// exchange will reuse.
//
// Between neighbour-list rebuilds the set of ghosts is frozen and update() moves each ghost
// with its source, exactly as LAMMPS's forward communication does.
#include <array>
#include <cstdint>
#include <vector>

#include "macromd/core/box.hpp"
#include "macromd/core/particles.hpp"
#include "macromd/domain/halo_exchange.hpp"

namespace macromd {

template <int D>
class PeriodicHalo final : public HaloExchange<D> {
 public:
  // Rebuilds all ghosts. Owned particles must lie in [lo, hi) along periodic axes (see
  // wrap_periodic_axes) and width must not exceed the box length on a periodic axis.
  void build(Particles<D>& particles, const Box<D>& box, double width) override;
  // Moves ghosts to their sources' current positions and velocities.
  void update(Particles<D>& particles) const override;

  [[nodiscard]] std::size_t size() const override { return source_.size(); }
  // Owned particle a ghost copies.
  [[nodiscard]] std::uint32_t source(std::size_t ghost) const { return source_[ghost]; }

 private:
  std::vector<std::uint32_t> source_;         // owned index, per ghost
  std::array<std::vector<double>, D> shift_;  // displacement from the source, per ghost
};

}  // namespace macromd
