#pragma once
// manifest.json: what ran, where, how and how fast (docs/file-formats.md). Written when the run
// starts (status "running") and again when it ends, atomically each time.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "macromd/core/units.hpp"

namespace macromd {

struct Manifest {
  std::string scenario_file;
  std::string command_line;
  std::string name;
  int dimension = 2;
  std::uint64_t seed = 0;
  int threads = 1;
  std::string omp_wait_policy;  // as the run's threads wait (app/thread_policy.hpp)
  std::string host;
  std::string start_time;  // ISO 8601, UTC
  std::string end_time;
  std::int64_t particles = 0;
  std::int64_t steps = 0;          // completed
  std::int64_t planned_steps = 0;  // over all stages
  double wall_seconds = 0.0;
  double atom_steps_per_second = 0.0;
  std::int64_t neighbor_rebuilds = 0;
  std::int64_t lost = 0;
  std::string status = "running";  // running, completed, failed, unstable, interrupted
  std::string error;
  int exit_status = 0;
  std::optional<UnitSystem> units;  // the scenario's [units], written as "units" when set
  // thermo.csv's conventions ([output] thermo_norm, thermo_com), written as "thermo".
  std::string thermo_norm = "per-particle";
  std::string thermo_com = "removed";
  // Wall-clock seconds per phase of the step (engine/phase_timers.hpp), written as "timings"
  // when the run has ended.
  std::vector<std::pair<std::string, double>> timings;
  // MPI ranks of the run and their grid ("2x1"), written as "ranks" and "processors" when the
  // run had more than one.
  int ranks = 1;
  std::string processors;
  // Of a run on several ranks: max / mean over the ranks of their work seconds over the whole
  // run (timing.csv has it per thermo interval), the --balance interval and the balances made;
  // written as "imbalance", "balance_every" and "balances".
  std::optional<double> imbalance;
  std::int64_t balance_every = 0;
  std::int64_t balances = 0;
  // A resumed run (`macromd resume`): the step and checkpoint it continued from, written as
  // "resumed"; steps counts the whole run, wall_seconds and atom_steps_per_second this process.
  std::optional<std::int64_t> resumed_at_step;
  std::string resumed_from;
};

[[nodiscard]] std::string manifest_json(const Manifest& m);
void write_manifest(const std::string& path, const Manifest& m);
[[nodiscard]] std::string utc_now_iso8601();
[[nodiscard]] std::string host_name();

}  // namespace macromd
