#pragma once
// The books of the tools: for every kinematic group (a tool) and fixed group (a holder, a
// wall of particles), the force the rest of the system exerts on it, and for tools the work
// they have done on the system, how far they have travelled and how far since first contact.
//
// Work. A tool moves at prescribed velocity u; moving it by u dt changes the potential energy
// by -F . u dt, where F is the total force on the tool's particles. Summed with the trapezoid
// rule over each step,  W += -(F(n) + F(n+1))/2 . u(n) dt,  this is the energy the tool has
// put into the system: total energy(t) - total energy(0) = W(t) in an otherwise isolated run
// (tests/physics/tool_work_test.cpp checks the books close).
//
// Penetration. The tool's travel since the first step at which the rest of the system pushed
// on it (a net force above the round-off of its internal forces); zero before contact.
//
// Sums run serially over each group's particles in index order: deterministic for any number
// of threads. On several ranks each rank sums the members it owns and the totals come from
// RankSums (rank order), so every rank keeps the same books.
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/core/rank_sums.hpp"
#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"

namespace macromd {

template <int D>
struct ToolAccount {
  int group = 0;
  std::string name;
  bool kinematic = false;    // a tool; otherwise a fixed group
  Vec<D> force{};            // on the group's particles, at the current step
  double work = 0.0;         // by the tool on the system since the start
  double travel = 0.0;       // distance moved since the start
  double penetration = 0.0;  // distance moved since first contact
  bool in_contact = false;
};

template <int D>
class ToolLedger {
 public:
  // Opens an account for every kinematic and fixed group.
  void open(const System<D>& system);
  [[nodiscard]] bool empty() const { return accounts_.empty(); }

  // Records each tool's velocity for the step about to be taken (before the drift).
  void before_step(const System<D>& system);
  // After F(n+1) is known: new forces, and the step's work and travel.
  void after_forces(const System<D>& system, double dt, const RankSums& ranks = kOneRank);
  // Forces at the start, before any step.
  void start(const System<D>& system, const RankSums& ranks = kOneRank);

  [[nodiscard]] const std::vector<ToolAccount<D>>& accounts() const { return accounts_; }

  // The books (accounts and the velocities of the step being taken), for checkpoints; reading
  // requires the ledger to have been opened on the same groups.
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);

 private:
  // Members by index, made anew when the sort epoch changed (Particles::layout_epoch).
  void refresh_members(const System<D>& system);
  struct GroupForce {
    Vec<D> force;
    bool touched;  // the net force exceeds the round-off of the group's internal forces
  };
  // Total force on every account's particles, over all ranks.
  [[nodiscard]] std::vector<GroupForce> forces_on(const System<D>& system,
                                                  const RankSums& ranks) const;

  std::vector<ToolAccount<D>> accounts_;
  std::vector<std::vector<std::uint32_t>> members_;  // particle indices per account
  std::vector<Vec<D>> step_velocity_;
  std::uint64_t members_epoch_ = 0;
  bool members_valid_ = false;
};

}  // namespace macromd
