#pragma once
// Pairs that the pair loop must skip: the partners of every unbroken bond with exclude_lj
// (core/bond.hpp). The neighbour list leaves them out of its rows when it is built, as LAMMPS
// leaves out special neighbours, so that the pair loop needs no test of its own and a bonded
// pair feels exactly the spring. Held per owned particle (in the current order) as the sorted
// ids of its excluded partners; a partner is excluded in all its periodic copies.
//
// A bond that breaks stops being an exclusion: BondForce adds the pair's interaction in the
// step it breaks and bumps System::exclusion_changes, which makes the list rebuild (and these
// exclusions with it) at the next update.
#include <cstdint>
#include <span>
#include <vector>

#include "macromd/core/bond.hpp"

namespace macromd {

class Exclusions {
 public:
  // From `bonds`, for owned particles with ids `ids` (index i has id ids[i]). A bond excludes
  // its partner's id from each of its ends that is owned here, wherever the partner is (an
  // owned particle, a ghost from another MPI rank, or gone).
  void build(std::span<const Bond> bonds, std::span<const std::int64_t> ids);

  [[nodiscard]] bool empty() const { return partners_.empty(); }
  // The ids excluded for owned particle i, sorted.
  [[nodiscard]] std::span<const std::int64_t> of(std::size_t i) const {
    return {partners_.data() + start_[i], partners_.data() + start_[i + 1]};
  }

 private:
  std::vector<std::uint32_t> start_;
  std::vector<std::int64_t> partners_;
};

}  // namespace macromd
