#pragma once
// timing.csv of a run on several MPI ranks (docs/file-formats.md): how evenly the ranks share
// the work, on the thermo log's steps. Timings depend on the machine and its load, so they
// never go in thermo.csv, which stays a deterministic function of the scenario; this file is
// the place for them. Columns:
//   step, balances            the step, and load balances so far (parallel/load_balance.hpp)
//   work_max, work_mean       seconds of work (each rank's own computation: integrate,
//                             neighbour and force phases) since the previous row, slowest rank
//                             and mean over the ranks
//   imbalance                 work_max / work_mean (1: perfectly even)
//   particles_max, particles_mean   owned particles at this step
// Written by rank 0 as timing.csv.part and renamed at the end (io/part_file.hpp).
#include <string>
#include <vector>

#include "macromd/engine/simulation.hpp"
#include "macromd/io/part_file.hpp"

namespace macromd {

template <int D>
class TimingLog final : public Observer<D> {
 public:
  TimingLog(std::int64_t interval, std::string path, const Simulation<D>& sim);

  // Reads no particle state: a due step costs no energy tally.
  [[nodiscard]] bool needs_state() const override { return false; }
  [[nodiscard]] bool in_checkpoint() const override { return false; }
  void observe(const System<D>& system, const StepInfo<D>& info) override;
  void finish(const System<D>& system) override;

  // max / mean of every rank's work seconds over the whole run so far (for manifest.json).
  [[nodiscard]] double overall_imbalance() const;

 private:
  PartFile file_;
  const Simulation<D>& sim_;
  std::vector<double> previous_;  // each rank's work seconds at the previous row
};

}  // namespace macromd
