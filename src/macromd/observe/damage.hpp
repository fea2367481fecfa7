#pragma once
// Coordination, damage and fragments of the particles over a run, from their contacts
// (observe/contacts.hpp):
//   coordination_i  number of contacts of particle i now;
//   damage_i        1 - (initial contacts of i still in contact now) / (initial contacts of i),
//                   the fraction of its first-seen neighbours it has lost: 0 in intact material,
//                   about 1/2 on the faces of a crack in a crystal (paper Fig. 6); 0 for a
//                   particle that started with no contacts;
//   fragments       connected clusters of the contact graph, and the size of the largest.
// The initial contacts are those of the first update (step 0 of a run, or its first
// observation), remembered by particle id, since owned indices change at every neighbour-list
// rebuild.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"
#include "macromd/observe/contacts.hpp"
#include "macromd/observe/fragments.hpp"

namespace macromd {

template <int D>
class DamageTracker {
 public:
  // `factor`: contact distance in pair sigma. `fragments`: also count fragments at each update.
  explicit DamageTracker(double factor = 1.5, bool fragments = false)
      : factor_(factor), count_fragments_(fragments) {}

  // Finds the contacts at the system's current step (the first call also records them as the
  // initial ones) and the per-particle values below, by owned index at that step.
  void update(const System<D>& system);

  [[nodiscard]] double factor() const { return factor_; }
  [[nodiscard]] bool counts_fragments() const { return count_fragments_; }
  // The step of the last update (-1 before the first).
  [[nodiscard]] std::int64_t step() const { return step_; }
  [[nodiscard]] const std::vector<double>& coordination() const { return coordination_; }
  [[nodiscard]] const std::vector<double>& damage() const { return damage_; }
  [[nodiscard]] const FragmentCount& fragments() const { return fragments_; }
  [[nodiscard]] const ContactList& contacts() const { return contacts_; }

  // The initial contacts (what the run remembers), for checkpoints. The values of the last
  // update are not saved: the next update makes them anew.
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);

 private:
  double factor_;
  bool count_fragments_;
  std::int64_t step_ = -1;
  bool recorded_ = false;
  // Initial contacts by id, in compressed rows: ids initial_ids_[initial_start_[k] ..
  // initial_start_[k + 1]) for the particle whose id maps to k in initial_row_; sorted.
  std::unordered_map<std::int64_t, std::size_t> initial_row_;
  std::vector<std::size_t> initial_start_{0};
  std::vector<std::int64_t> initial_ids_;
  ContactList contacts_;
  std::vector<double> coordination_;
  std::vector<double> damage_;
  FragmentCount fragments_;
};

}  // namespace macromd
