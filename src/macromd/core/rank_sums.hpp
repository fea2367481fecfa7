#pragma once
// Sums over the ranks of a distributed run, for the step operations that total something over
// every particle: the rescaling thermostat's kinetic energy and momentum, the force on a tool or
// on a wall, an explosion's energy terms. Each rank sums its own particles (in its index order)
// and RankSums adds those partial sums; parallel/communicator.hpp's implementation adds them in
// rank order, so that every rank gets the same bits and the result does not depend on timing.
// A serial run's sums are its partial sums themselves (kOneRank): the same bits as before ranks
// existed.
//
// It sits in core/ because the operations that need it (integrate/, observe/) may not see
// parallel/ (docs/architecture.md, Layers); the engine hands them the run's RankSums in their
// StepContext.
#include <span>

namespace macromd {

class RankSums {
 public:
  virtual ~RankSums() = default;
  // Replaces each of `values` by its sum over the ranks (collective: every rank passes as
  // many values, in the same order).
  virtual void sum(std::span<double> values) const = 0;
  // True when the run has one rank, and sum() changes nothing.
  [[nodiscard]] virtual bool single() const = 0;
};

// The sums of a run on one rank: nothing to add.
class OneRankSums final : public RankSums {
 public:
  void sum(std::span<double> /*values*/) const override {}
  [[nodiscard]] bool single() const override { return true; }
};

inline const OneRankSums kOneRank{};

}  // namespace macromd
