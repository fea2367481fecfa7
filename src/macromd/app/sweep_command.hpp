#pragma once
// `macromd sweep SCENARIO --set-list key=v1,v2,v3`: one run per value (zipped over several
// keys), optionally K replicas per value with different seeds, then a convergence table and plot
// of the field differences between successive values, and mean / standard-deviation maps of the
// replicas (docs/fields.md).
#include <string>
#include <vector>

#include "macromd/app/commands.hpp"

namespace macromd {

struct SweepOptions : CommonOptions {
  std::vector<std::string> set_lists;  // key=v1,v2,... ; all of the same length, zipped
  std::string series;                  // or: the scenario's own [[sweep]] of this name
  int replicas = 0;                    // 0: one run per value, no replica directories
  std::string out;                     // default runs/<simulation.name>-sweep
  std::string name = "fields";         // field output compared
  bool force = false;
  std::string command_line;
};

// One `--set-list` argument: key and values. Values are split at commas outside brackets and
// quotes, so `box.hi=[60,40],[120,80]` has two values.
struct SetList {
  std::string key;
  std::vector<std::string> values;
};
[[nodiscard]] SetList parse_set_list(const std::string& argument);

// The run directory name of value i: `<i>_<key>=<value>[_<key2>=<value2>...]`, with characters
// other than letters, digits and `._-=,+` replaced by `_`.
[[nodiscard]] std::string sweep_entry_name(std::size_t i, const std::vector<SetList>& lists);

// What the sweep writes after its runs, given the value directories in order (each a run
// directory, or with replicas > 0 the parent of rep0 ... rep<K-1>): mean/ and std/ maps in each
// value directory (replicas >= 2), convergence.csv and convergence.png in `dir`. `labels` name
// the values (for the table), `x` places them on the plot's axis. Returns the table rows.
struct ConvergenceRow {
  std::string from, to;
  double x = 0.0;
  std::string field;
  std::size_t cells = 0;
  double l1 = 0.0, l2 = 0.0, linf = 0.0;
};
std::vector<ConvergenceRow> write_sweep_results(const std::string& dir,
                                                const std::vector<std::string>& value_dirs,
                                                const std::vector<std::string>& labels,
                                                const std::vector<double>& x, int replicas,
                                                const std::string& name,
                                                const std::string& x_label);

// summary.csv: one row per run (`run`, `replica`, each swept key, `x`), then the last row of
// every thermo.csv column and of every probe file's columns (`probe.<name>.<column>`).
// `runs` are the run directories in order, `values[i]` the swept values of run i; `extra`
// columns (one value per run, e.g. a `[[sweep]] plot` entry "min:column") come last.
struct SummaryColumn {
  std::string name;
  std::vector<double> values;
};
void write_sweep_summary(const std::string& dir, const std::vector<std::string>& runs,
                         const std::vector<std::string>& keys,
                         const std::vector<std::vector<std::string>>& values,
                         const std::vector<double>& x, int copies,
                         const std::vector<SummaryColumn>& extra = {});

int sweep_command(const SweepOptions& options);

}  // namespace macromd
