#pragma once
// Bonds of a body: springs between the nearest neighbours of its lattice (paper section 5:
// "the harmonic potential ... with the range concerning the nearest neighbours only").
//
// The body's spacing s is measured from its particles, the median over them of the distance
// to the nearest other particle of the body: the lattice spacing for a crystal fill (exactly,
// up to round-off), a typical separation for a random fill or an imported configuration. Every
// two particles of the body closer than factor * s are bonded, with the distance they have now
// as rest length, so the body starts unstrained. factor = 1.2 bonds a square lattice's 4 or a
// hex lattice's 6 nearest neighbours; 1.5 adds a square lattice's diagonals (shear stiffness).
// Distances along periodic axes are to the nearest image (such a bond crosses the face).
#include <cstddef>
#include <vector>

#include "macromd/core/bond.hpp"
#include "macromd/core/box.hpp"
#include "macromd/core/particles.hpp"

namespace macromd {

// Median nearest-neighbour distance of particles [first, last); 0 with fewer than two.
template <int D>
[[nodiscard]] double nearest_neighbour_spacing(const Particles<D>& particles, std::size_t first,
                                               std::size_t last, const Box<D>& box);

// One bond, copied from `prototype` (stiffness, damping, break_strain, exclude_lj), for every
// pair of particles of [first, last) closer than `reach`, with rest length their present
// distance; pairs in order of (lower index, higher index). `reach` must be below half of every
// periodic box length.
template <int D>
[[nodiscard]] std::vector<Bond> bond_neighbours(const Particles<D>& particles, std::size_t first,
                                                std::size_t last, const Box<D>& box, double reach,
                                                const Bond& prototype);

// One bond for every pair of a particle of [first, last) and one of [other_first, other_last)
// closer than `reach` (joining two bodies: a parachute's lines to its canopy); pairs in order
// of the first range's index, then the other's.
template <int D>
[[nodiscard]] std::vector<Bond> bond_across(const Particles<D>& particles, std::size_t first,
                                            std::size_t last, std::size_t other_first,
                                            std::size_t other_last, const Box<D>& box, double reach,
                                            const Bond& prototype);

}  // namespace macromd
