#pragma once
// A system's particles as one extended XYZ frame (species, positions, velocities, ids, body):
// what `macromd init` writes, and the last good state an unstable run leaves behind.
#include "macromd/core/system.hpp"
#include "macromd/engine/last_good_state.hpp"
#include "macromd/io/extxyz.hpp"

namespace macromd {

template <int D>
[[nodiscard]] XyzFrame system_frame(const System<D>& system);

// `good`'s particles in `system`'s box, species and groups; its velocities are half-step ones,
// said so by the comment key Velocity=half_step.
template <int D>
[[nodiscard]] XyzFrame last_good_frame(const System<D>& system, const LastGoodState<D>& good);

}  // namespace macromd
