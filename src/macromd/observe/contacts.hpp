#pragma once
// Contacts: the pairs of owned particles closer than `factor` times the sigma of their pair
// (default 1.5: a hex or fcc crystal's nearest neighbours, not its second shell). They are the
// graph behind coordination, damage (the fraction of a particle's initial contacts it has lost,
// a crack indicator as in the paper's Fig. 6) and fragments (connected clusters).
//
// The search bins the owned particles into its own cells at least one contact distance wide
// and, along periodic axes, takes the nearest image of each pair. It does not use the engine's
// ghosts: their layer is cutoff + skin wide, which for a purely repulsive pair (cutoff 1.12
// sigma) is thinner than the contact distance. Contacts are an analysis on one process; with
// MPI domains they will need a halo of their own width.
#include <cstdint>
#include <span>
#include <vector>

#include "macromd/core/system.hpp"

namespace macromd {

// Contacts of owned particles in compressed rows: the partners of owned index i are
// partner[start[i] .. start[i + 1]), owned indices in increasing order; each pair appears in
// both rows.
struct ContactList {
  std::vector<std::uint32_t> start{0};
  std::vector<std::uint32_t> partner;

  [[nodiscard]] std::size_t size() const { return start.size() - 1; }
  [[nodiscard]] std::uint32_t count(std::size_t i) const { return start[i + 1] - start[i]; }
  [[nodiscard]] std::span<const std::uint32_t> of(std::size_t i) const {
    return {partner.data() + start[i], partner.data() + start[i + 1]};
  }
};

// Throws InputError when factor x the largest pair sigma is not > 0 or is not shorter than half
// the box along a periodic axis (the nearest image would then be ambiguous).
template <int D>
void validate_contact_distance(const Box<D>& box, const PairTable& pairs, double factor);

// The contacts of the owned particles of `system` at its current positions.
template <int D>
[[nodiscard]] ContactList find_contacts(const System<D>& system, double factor);

}  // namespace macromd
