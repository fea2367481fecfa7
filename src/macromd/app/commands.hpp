#pragma once
// The subcommands of `macromd`. Each returns the process exit status: 0 success, 1 a failed
// run, 2 bad input (InputError is thrown and mapped to 2 by main).
#include <optional>
#include <string>
#include <vector>

#include "macromd/scenario/scenario.hpp"

namespace macromd {

struct CommonOptions {
  std::string scenario;
  std::vector<std::string> sets;  // --set key.path=value, in order
  int threads = 0;                // 0: OpenMP's default
  std::string max_memory;         // --max-memory: the memory a run may use (app/memory_estimate)
};

struct RunOptions : CommonOptions {
  std::string out;  // run directory; default runs/<name>
  bool force = false;
  bool quiet = false;
  std::string command_line;
  std::string processors;  // --processors PxQ[xR]: the processor grid of a run on several ranks
  std::int64_t balance_every = 0;  // --balance K: load balance at start and every K steps (0: off)
};

struct ResumeOptions {  // `macromd resume RUN_DIR` (app/run_command.cpp)
  std::string run_dir;
  int threads = 0;
  std::string max_memory;
  bool quiet = false;
  std::string command_line;
  std::string processors;  // on several MPI ranks: the grid, "PxQ[xR]" (default: chosen)
};

struct RenderOptions {  // `macromd render RUN_DIR ...` (app/render_command.cpp)
  std::string run_dir;
  std::optional<int> frame;                   // index into the trajectory's frames; unset: the last
  bool all = false;                           // every frame, and a movie if ffmpeg exists
  std::string color_by, size, colormap, out;  // empty: the run's image settings
  std::vector<double> range;                  // MIN,MAX of the colour bar
  bool no_movie = false;
};

struct FromLammpsOptions {  // `macromd from-lammps IN_FILE ...` (app/from_lammps_command.cpp)
  std::string input;
  std::string out;                     // scenario file; empty: standard output
  std::vector<std::string> variables;  // --var NAME=VALUE, as LAMMPS's -var NAME VALUE
  bool statistical = false;            // --statistical: velocity create as a body temperature
};

int run_command(const RunOptions& options);
// Continues the run in options.run_dir from its newest valid checkpoint, with the scenario it
// was resolved to when it started (its scenario.resolved.toml).
int resume_command(const ResumeOptions& options);
int from_lammps_command(const FromLammpsOptions& options);
// The body of `run` for a scenario already read (options.scenario and .sets are not looked at):
// what `sweep` calls once per value.
int run_loaded_scenario(const Scenario& scenario, const RunOptions& options);
// `ranks` > 0: also the processor grid and particles per rank of a run on that many ranks
// (`processors` overrides the grid, as run's --processors).
int check_command(const CommonOptions& options, int ranks = 0, const std::string& processors = {});
int init_command(const CommonOptions& options, const std::string& out_file);
// `macromd units`: the SI map of the scenario's [units]; `sizes` are particle counts for the
// scaling table (empty: N/4, N, 4N, 16N).
int units_command(const CommonOptions& options, const std::vector<double>& sizes);
int render_command(const RenderOptions& options);

}  // namespace macromd
