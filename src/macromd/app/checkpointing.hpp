#pragma once
// Checkpoints of a run (docs/reliability.md): when they are due ([output.checkpoint] every
// steps, every minutes of wall time, and always when a signal stops the run), what they hold,
// and finding the newest usable one for `macromd resume`.
//
// A checkpoint (io/checkpoint_file.hpp, in RUN_DIR/checkpoints/) has three sections:
//   position  where the run stands: the stage, the steps done in it, the run's first step
//   engine    Simulation::write_state: system, clock, neighbour list, step operations, outputs
//   outputs   the growing output files' lengths and hashes (io/output_files.hpp)
// and the scenario hash: xxHash64 of scenario.resolved.toml, which the resume reads the run from.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/engine/simulation.hpp"
#include "macromd/io/checkpoint_store.hpp"
#include "macromd/io/output_files.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// Where a run stands between two steps.
struct RunPosition {
  std::size_t stage = 0;        // the stage being run (or just finished)
  std::int64_t stage_done = 0;  // steps of it done
  std::int64_t first_step = 0;  // the step the run started at
};

inline constexpr const char* kCheckpointFolder = "checkpoints";

// The scenario hash of a run: of its resolved scenario's text.
[[nodiscard]] std::uint64_t scenario_hash(const Scenario& scenario);

template <int D>
class Checkpointing {
 public:
  Checkpointing(const CheckpointSettings& settings, const std::string& run_dir,
                std::uint64_t scenario_hash);

  // Whether a checkpoint is due after the step the engine has just taken (by steps or time).
  [[nodiscard]] bool due(std::int64_t step) const;
  // Writes one (atomically; the oldest beyond `keep` go); returns its path. Throws RunError.
  std::string write(const Simulation<D>& sim, const RunPosition& position);

 private:
  CheckpointSettings settings_;
  std::string run_dir_;
  std::uint64_t scenario_hash_;
  CheckpointStore store_;
  std::chrono::steady_clock::time_point last_;
};

// The newest valid checkpoint of `run_dir` for this dimension and scenario hash, with the
// messages of newer ones that were rejected. Throws CheckpointError (exit 2) when none is usable.
struct LoadedCheckpoint {
  Checkpoint checkpoint;
  std::string path;
  std::vector<std::string> rejected;
  RunPosition position;
  std::vector<OutputFileRecord> outputs;
};
[[nodiscard]] LoadedCheckpoint load_checkpoint(const std::string& run_dir, int dimension,
                                               std::uint64_t scenario_hash);

}  // namespace macromd
