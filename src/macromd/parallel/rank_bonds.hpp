#pragma once
// Bonds across the ranks of a distributed run (force/bond_force.hpp evaluates each bond on the
// ranks that own one of its ends, reaching the other through the ghosts). Every rank holds the
// whole list of bonds, System::bonds; what must agree between them:
//
// - Broken flags. A rank marks the bonds it breaks; share_broken_bonds tells every rank, in
//   bond order, so that a particle that migrates finds its broken bonds broken, the neighbour
//   lists leave no broken bond's pair out, and rank 0's count (thermo's bonds_broken) is the
//   total. Called at every neighbour-list rebuild, before the list is built, and before
//   observers look.
// - Reach. A bond whose two ends are owned by different ranks is evaluated only if each end is
//   within the other's ghost layer (cutoff + skin). check_bond_reach, at every rebuild, finds
//   the bonds one of whose ends a rank owns while the other is neither owned nor a ghost there;
//   a rank that owns such a missing end stops the run as unstable (a bond stretched beyond the
//   ghost layer). A missing end that no rank owns has left the box, as in a serial run.
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/parallel/communicator.hpp"

namespace macromd {

// Collective. `shared` (one flag per bond, kept by the caller between calls) records the flags
// already shared; newly broken bonds of every rank are marked broken on all.
void share_broken_bonds(const Communicator& comm, std::vector<Bond>& bonds,
                        std::vector<char>& shared);

// Collective, after the halo is built. Throws InstabilityError on the rank that owns the far
// end of a bond another rank cannot reach.
template <int D>
void check_bond_reach(const Communicator& comm, const System<D>& system, double width);

}  // namespace macromd
