#pragma once
// The state of a simulation at one instant: box, species, groups and particles, plus the clock.
// Nothing here knows how it is integrated or written.
#include <cstdint>
#include <vector>

#include "macromd/core/box.hpp"
#include "macromd/core/group.hpp"
#include "macromd/core/particles.hpp"
#include "macromd/core/species.hpp"

namespace macromd {

template <int D>
struct System {
  Box<D> box;
  PairTable pairs;
  std::vector<Group<D>> groups{Group<D>{}};
  Particles<D> particles;

  std::int64_t step = 0;  // positions are at this whole step
  double time = 0.0;      // step * dt summed over stages
  std::int64_t lost = 0;  // particles removed through open faces so far
};

}  // namespace macromd
