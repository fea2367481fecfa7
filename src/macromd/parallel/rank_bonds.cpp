#include "macromd/parallel/rank_bonds.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

#include "macromd/core/instability_error.hpp"

namespace macromd {
namespace {

// The ids of particles 0..n-1 of `p`, sorted (owned only, or with the ghosts).
template <int D>
std::vector<std::int64_t> sorted_ids(const Particles<D>& p, std::size_t n) {
  std::vector<std::int64_t> ids(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(n));
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool has(const std::vector<std::int64_t>& sorted, std::int64_t id) {
  return std::binary_search(sorted.begin(), sorted.end(), id);
}

// A bond one of whose ends a rank owns while it cannot see the other.
struct Unreached {
  std::int64_t bond;
  std::int64_t missing;  // the id of the end that is not there
  std::int32_t rank;     // the rank that owns the other end
};

}  // namespace

void share_broken_bonds(const Communicator& comm, std::vector<Bond>& bonds,
                        std::vector<char>& shared) {
  shared.resize(bonds.size(), 0);
  std::vector<std::int64_t> fresh;
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (bonds[k].broken && !shared[k]) fresh.push_back(static_cast<std::int64_t>(k));
  for (const auto& bytes : comm.all_gather(as_bytes_of(fresh)))
    for (const std::int64_t k : records_of<std::int64_t>(bytes)) {
      bonds[static_cast<std::size_t>(k)].broken = true;
      shared[static_cast<std::size_t>(k)] = 1;
    }
}

template <int D>
void check_bond_reach(const Communicator& comm, const System<D>& system, double width) {
  const Particles<D>& p = system.particles;
  const std::vector<std::int64_t> owned = sorted_ids(p, p.n_local());
  const std::vector<std::int64_t> seen = sorted_ids(p, p.size());
  std::vector<Unreached> mine;
  for (std::size_t k = 0; k < system.bonds.size(); ++k) {
    const Bond& b = system.bonds[k];
    if (b.broken) continue;
    const bool own_a = has(owned, b.a), own_b = has(owned, b.b);
    if (own_a == own_b) continue;  // both here (or neither): nothing to reach
    const std::int64_t other = own_a ? b.b : b.a;
    if (!has(seen, other)) mine.push_back({static_cast<std::int64_t>(k), other, comm.rank()});
  }
  for (const auto& bytes : comm.all_gather(as_bytes_of(mine)))
    for (const Unreached& u : records_of<Unreached>(bytes)) {
      if (!has(owned, u.missing)) continue;
      const Bond& b = system.bonds[static_cast<std::size_t>(u.bond)];
      throw InstabilityError(fmt::format(
          "the run went unstable at step {}: the bond between particles {} and {} crosses the "
          "border between ranks {} and {} and is longer than the ghost layer ({:.4g}) that "
          "they share (stiffen the bonds, let them break, or run on fewer ranks)",
          system.step, b.a, b.b, u.rank, comm.rank(), width));
    }
}

template void check_bond_reach<2>(const Communicator&, const System<2>&, double);
template void check_bond_reach<3>(const Communicator&, const System<3>&, double);

}  // namespace macromd
