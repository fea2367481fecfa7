#pragma once
// Synthetic field windows in the field CSV layout (docs/fields.md), for tests of the reader,
// `compare` and `sweep`: values given as functions of the cell centre.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "macromd/io/atomic_file.hpp"
#include "macromd/io/field_csv_reader.hpp"

namespace macromd::testing {

using FieldFunction = std::function<double(const std::vector<double>&)>;

// A grid over [lo, hi] with `cells` per axis and one column per named function; cells for which
// `invalid` returns true are marked invalid and their values nan.
inline FieldData make_field_grid(
    std::vector<double> lo, std::vector<double> hi, std::vector<int> cells,
    const std::vector<std::pair<std::string, FieldFunction>>& fields, std::int64_t step = 100,
    double time = 0.5, const std::function<bool(const std::vector<double>&)>& invalid = {}) {
  FieldData g;
  g.dimension = static_cast<int>(cells.size());
  g.step = step;
  g.time = time;
  g.samples = 4;
  g.lo = std::move(lo);
  g.hi = std::move(hi);
  g.cells = std::move(cells);
  g.min_samples = 1;
  for (int a = 0; a < g.dimension; ++a) g.cell_size.push_back((g.hi[a] - g.lo[a]) / g.cells[a]);
  const std::vector<std::string> axes = {"x", "y", "z"};
  for (int a = 0; a < g.dimension; ++a) g.columns.push_back(axes[a]);
  g.columns.push_back("samples");
  g.columns.push_back("valid");
  for (const auto& f : fields) g.columns.push_back(f.first);
  g.values.assign(g.columns.size(), {});
  const std::size_t d = static_cast<std::size_t>(g.dimension);
  for (std::size_t k = 0; k < g.cell_count(); ++k) {
    std::vector<double> centre(d);
    std::size_t rest = k;
    for (std::size_t a = 0; a < d; ++a) {
      const std::size_t i = rest % static_cast<std::size_t>(g.cells[a]);
      rest /= static_cast<std::size_t>(g.cells[a]);
      centre[a] = g.lo[a] + (static_cast<double>(i) + 0.5) * g.cell_size[a];
    }
    const bool bad = invalid && invalid(centre);
    std::size_t c = 0;
    for (; c < d; ++c) g.values[c].push_back(centre[c]);
    g.values[c++].push_back(bad ? 0 : 10);
    g.values[c++].push_back(bad ? 0 : 1);
    for (const auto& f : fields) g.values[c++].push_back(bad ? std::nan("") : f.second(centre));
  }
  return g;
}

// Writes `grid` as window <step> of field output `name` of run directory `run`.
inline std::string write_window(const std::filesystem::path& run, const FieldData& grid,
                                const std::string& name = "fields") {
  const std::filesystem::path folder = run / "fields" / name;
  std::filesystem::create_directories(folder);
  const std::string path = (folder / field_window_file_name(grid.step)).string();
  write_file_atomically(path, format_field_data_csv(grid));
  return path;
}

}  // namespace macromd::testing
