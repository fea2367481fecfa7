#pragma once
// A sweep's result against its axis: for each entry of `[[sweep]] plot`, one value per run
// taken from the run's thermo.csv, drawn against the runs' x in DIR/plot.png (e.g. Fig. 4's
// depth of the projectile against the slab's temperature). An entry is
//   "column"       the column's last value (as in summary.csv),
//   "min:column"   its smallest value over the run (e.g. the deepest point of a centre of mass),
//   "max:column"   its largest.
// The reduced values are also summary.csv columns, named as the entry.
#include <string>
#include <vector>

namespace macromd {

struct PlotEntry {
  enum class Reduce { kLast, kMin, kMax };
  std::string name;    // as written, "min:body.projectile.com_y"
  std::string column;  // the thermo column
  Reduce reduce = Reduce::kLast;
};

// Splits "min:col" / "max:col" / "col"; an empty column after the prefix is returned as is
// (the parser refuses it).
[[nodiscard]] PlotEntry parse_plot_entry(const std::string& entry);

// The entry's value for one run directory; RunError naming the file when thermo.csv lacks the
// column or has no row.
[[nodiscard]] double reduce_thermo(const std::string& run, const PlotEntry& entry);

// values[e][r]: entry e of run r. Writes DIR/plot.png.
void write_sweep_plot(const std::string& dir, const std::vector<PlotEntry>& entries,
                      const std::vector<std::vector<double>>& values, const std::vector<double>& x,
                      const std::string& x_label, const std::string& y_label);

}  // namespace macromd
