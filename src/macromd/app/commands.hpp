#pragma once
// The subcommands of `macromd`. Each returns the process exit status: 0 success, 1 a failed
// run, 2 bad input (InputError is thrown and mapped to 2 by main).
#include <string>
#include <vector>

namespace macromd {

struct CommonOptions {
  std::string scenario;
  std::vector<std::string> sets;  // --set key.path=value, in order
  int threads = 0;                // 0: OpenMP's default
};

struct RunOptions : CommonOptions {
  std::string out;  // run directory; default runs/<name>
  bool force = false;
  bool quiet = false;
  std::string command_line;
};

int run_command(const RunOptions& options);
int check_command(const CommonOptions& options);
int init_command(const CommonOptions& options, const std::string& out_file);
// `macromd units`: the SI map of the scenario's [units]; `sizes` are particle counts for the
// scaling table (empty: N/4, N, 4N, 16N).
int units_command(const CommonOptions& options, const std::vector<double>& sizes);

}  // namespace macromd
