#pragma once
// The state of a simulation at one instant: box, species, groups, particles and the bonds
// between them, plus the clock. Nothing here knows how it is integrated or written.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "macromd/core/bond.hpp"
#include "macromd/core/box.hpp"
#include "macromd/core/group.hpp"
#include "macromd/core/particles.hpp"
#include "macromd/core/species.hpp"
#include "macromd/core/wall.hpp"

namespace macromd {

template <int D>
struct System {
  Box<D> box;
  PairTable pairs;
  std::vector<Group<D>> groups{Group<D>{}};
  Particles<D> particles;
  std::vector<Bond> bonds;  // springs between particle ids (force/bond_force.hpp)
  std::vector<Wall> walls;  // analytic planes (force/wall_force.hpp, integrate/wall_motion.hpp)

  std::int64_t step = 0;  // positions are at this whole step
  double time = 0.0;      // step * dt summed over stages
  std::int64_t lost = 0;  // particles removed through open faces so far
  // Bumped whenever the pairs that bonds exclude from the pair loop change (a bond with
  // exclude_lj breaks): the neighbour list rebuilds its rows at the next update.
  std::int64_t exclusion_changes = 0;

  // Bonds that have broken so far (they stay in `bonds`, marked, and exert nothing).
  [[nodiscard]] std::size_t broken_bonds() const {
    return static_cast<std::size_t>(
        std::count_if(bonds.begin(), bonds.end(), [](const Bond& b) { return b.broken; }));
  }
};

}  // namespace macromd
