#pragma once
// Checkpoints of a run (docs/reliability.md): when they are due ([output.checkpoint] every
// steps, every minutes of wall time, and always when a signal stops the run), what they hold,
// and finding the newest usable one for `macromd resume`.
//
// A checkpoint (io/checkpoint_file.hpp, in RUN_DIR/checkpoints/) has three sections:
//   position  where the run stands: the stage, the steps done in it, the run's first step
//   engine    Simulation::write_state: system, clock, neighbour list, step operations, outputs
//   outputs   the growing output files' lengths and hashes (io/output_files.hpp)
//   layout    (several ranks only) each rank's particles in its order and the grid's faces
//             (Simulation::write_layout), for a bitwise resume on as many ranks
// and the scenario hash: xxHash64 of scenario.resolved.toml, which the resume reads the run from.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/engine/simulation.hpp"
#include "macromd/io/checkpoint_store.hpp"
#include "macromd/io/output_files.hpp"
#include "macromd/parallel/communicator.hpp"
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

  // A run over comm's ranks (every rank has one; only rank 0's run directory is used): then
  // due() and write() are collective.
  void set_ranks(const Communicator& comm) { comm_ = &comm; }

  // Whether a checkpoint is due after the step the engine has just taken (by steps or time;
  // on several ranks, by rank 0's clock).
  [[nodiscard]] bool due(std::int64_t step) const;
  // Writes one (atomically; the oldest beyond `keep` go); returns its path. Throws RunError.
  // On several ranks the state is gathered (Simulation::write_state), rank 0 writes it, and a
  // failure to write is every rank's (AgreedFailure, parallel/agreed_failure.hpp); the path is
  // rank 0's.
  std::string write(const Simulation<D>& sim, const RunPosition& position);

 private:
  CheckpointSettings settings_;
  std::string run_dir_;
  std::uint64_t scenario_hash_;
  CheckpointStore store_;
  std::chrono::steady_clock::time_point last_;
  const Communicator* comm_ = nullptr;

  [[nodiscard]] bool due_here(std::int64_t step) const;
  std::string write_file(const std::string& engine, std::int64_t step, const RunPosition& position,
                         const StateWriter* layout = nullptr);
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
// The same for a run over comm's ranks: rank 0 reads the checkpoint and sends where the run
// stands and its engine section to every rank (the others need not see the run directory; their
// LoadedCheckpoint has no path, outputs or rejected list). A checkpoint rank 0 refuses (another
// scenario, none valid) is refused on every rank, with the same exit status; rank 0 says why.
[[nodiscard]] LoadedCheckpoint load_checkpoint_on_ranks(const Communicator& comm,
                                                        const std::string& run_dir, int dimension,
                                                        std::uint64_t scenario_hash);

}  // namespace macromd
