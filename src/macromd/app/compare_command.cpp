// `macromd compare RUN_A RUN_B`: the L1 / L2 / Linf differences of two runs' fields on a common
// grid in scaled coordinates.
#include "macromd/app/compare_command.hpp"

#include <fmt/format.h>

#include <cmath>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"

namespace macromd {

FieldData pick_field_window(const std::string& run_dir, const std::string& name,
                            std::optional<double> time) {
  const std::vector<FieldWindowFile> windows = list_field_windows(run_dir, name);
  if (!time) return read_field_csv(windows.back().path);
  FieldData best;
  bool have = false;
  for (const FieldWindowFile& w : windows) {
    FieldData g = read_field_csv(w.path);
    if (!have || std::abs(g.time - *time) < std::abs(best.time - *time)) {
      best = std::move(g);
      have = true;
    }
  }
  return best;
}

std::string difference_csv(const std::vector<FieldDifference>& rows) {
  std::string out = "field,cells,l1,l2,linf\n";
  for (const FieldDifference& d : rows)
    out += fmt::format("{},{},{},{},{}\n", d.field, d.cells, d.l1, d.l2, d.linf);
  return out;
}

namespace {

[[nodiscard]] std::string describe(const FieldData& g) {
  std::string cells;
  for (const int c : g.cells) cells += fmt::format("{}{}", cells.empty() ? "" : "x", c);
  return fmt::format("step {}, time {:.6g}, {} cells", g.step, g.time, cells);
}

}  // namespace

int compare_command(const CompareOptions& options) {
  const FieldData a = pick_field_window(options.run_a, options.name, options.time);
  const FieldData b = pick_field_window(options.run_b, options.name, options.time);
  const std::vector<FieldDifference> rows = compare_fields(a, b, options.fields);
  const FieldData& common = coarser_grid(a, b) == 0 ? a : b;
  fmt::print("A: {} ({})\nB: {} ({})\n", options.run_a, describe(a), options.run_b, describe(b));
  fmt::print("common grid: {} (scaled coordinates)\n",
             describe(common).substr(describe(common).rfind(", ") + 2));
  fmt::print("{:<24} {:>8} {:>14} {:>14} {:>14}\n", "field", "cells", "L1", "L2", "Linf");
  for (const FieldDifference& d : rows)
    fmt::print("{:<24} {:>8} {:>14.6g} {:>14.6g} {:>14.6g}\n", d.field, d.cells, d.l1, d.l2,
               d.linf);
  if (!options.csv.empty()) write_file_atomically(options.csv, difference_csv(rows));
  return 0;
}

}  // namespace macromd
