#pragma once
// What the non-periodic faces do to particles (see box.hpp): reflection after a drift, and
// removal of particles that have left through an open face.
#include <cstdint>

#include "macromd/core/system.hpp"

namespace macromd {

// Maps a coordinate into [lo, lo + length) by whole box lengths.
[[nodiscard]] double wrap_periodic(double x, double lo, double length);

// Wraps the owned particles into [lo, hi) along every periodic axis, counting the box lengths
// each was moved by in Particles::image (LAMMPS image flags).
template <int D>
void wrap_periodic_axes(System<D>& system);

// Mirrors every owned particle that crossed a reflecting face back into the box and reverses
// its normal velocity. Elastic: kinetic energy is unchanged.
template <int D>
void reflect_at_walls(System<D>& system);

// True if any owned particle is outside the box along an open axis.
template <int D>
[[nodiscard]] bool any_escaped(const System<D>& system);

// Removes owned particles outside the box along open axes (no ghosts may exist) and adds them
// to system.lost. Returns how many were removed.
template <int D>
std::int64_t remove_escaped(System<D>& system);

}  // namespace macromd
