#pragma once
// The whole system on rank 0, for observers: every rank sends its owned particles (state,
// forces, energies, virials and whole-step velocities) and rank 0 lays them out in increasing id
// order, with the replicated rest of the system (box, species, groups, walls, clock, lost
// count). Writers then see one system, as in a serial run, and files keep the serial structure
// whatever the number of ranks; a sum rank 0 takes over it runs in id order, so it does not
// depend on the rank count either. The price is O(N) memory and traffic on rank 0 on steps an
// observer is due.
#include <algorithm>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/parallel/communicator.hpp"

namespace macromd {

template <int D>
struct GatheredSystem {
  System<D> system;
  Columns<D> velocity;  // whole-step velocities, in the same order
};

// Collective. On rank 0 fills `out`; elsewhere leaves it alone. `velocity` are the whole-step
// velocities of the owned particles.
template <int D>
void gather_system(const Communicator& comm, const System<D>& local,
                   const NoDeduce<Columns<D>>& velocity, GatheredSystem<D>& out);

// Every rank's records (trivially copyable, with an `id` member) on rank 0, in increasing id
// order; empty elsewhere. Collective.
template <typename Record>
[[nodiscard]] std::vector<Record> gather_by_id(const Communicator& comm,
                                               const std::vector<Record>& mine) {
  std::vector<Record> records;
  for (const auto& bytes : comm.gather(as_bytes_of(mine))) {
    const std::vector<Record> part = records_of<Record>(bytes);
    records.insert(records.end(), part.begin(), part.end());
  }
  std::sort(records.begin(), records.end(),
            [](const Record& a, const Record& b) { return a.id < b.id; });
  return records;
}

// Sums each rank's values element-wise on rank 0, adding the ranks in rank order (every rank
// must pass as many); the result is left in `values` on rank 0.
void sum_on_root(const Communicator& comm, std::vector<double>& values);

}  // namespace macromd
