#include "macromd/io/field_csv.hpp"

#include <fmt/format.h>

#include <iterator>

namespace macromd {

std::string field_window_stem(std::int64_t step) { return fmt::format("window_{:09d}", step); }

std::string format_field_csv(const FieldWindow& w) {
  const FieldGrid& g = w.grid;
  const int dim = g.dimension;
  fmt::memory_buffer out;
  const auto put = std::back_inserter(out);
  const auto vector = [dim](const auto& values) {
    std::string s;
    for (int a = 0; a < dim; ++a) s += fmt::format("{}{}", a ? " " : "", values[a]);
    return s;
  };
  fmt::format_to(put, "# macromd field 1\n# dimension = {}\n# step = {}\n# time = {}\n", dim,
                 w.step, w.time);
  fmt::format_to(put, "# samples = {}\n# lo = {}\n# hi = {}\n# cells = {}\n# cell_size = {}\n",
                 w.samples, vector(g.lo), vector(g.hi), vector(g.cells), vector(g.cell_size));
  fmt::format_to(put, "# min_samples = {}\n", w.min_samples);

  constexpr const char* kAxes[] = {"x", "y", "z"};
  for (int a = 0; a < dim; ++a) fmt::format_to(put, "{}{}", a ? "," : "", kAxes[a]);
  for (const auto& c : w.table.columns) fmt::format_to(put, ",{}", c.name);
  out.push_back('\n');

  const std::int64_t nz = dim == 3 ? g.cells[2] : 1;
  for (std::int64_t k = 0; k < nz; ++k)
    for (std::int64_t j = 0; j < g.cells[1]; ++j)
      for (std::int64_t i = 0; i < g.cells[0]; ++i) {
        const std::size_t b = g.flat(i, j, k);
        const std::int64_t index[3] = {i, j, k};
        for (int a = 0; a < dim; ++a)
          fmt::format_to(put, "{}{}", a ? "," : "", g.centre(a, index[a]));
        // samples and valid are counts: written as integers.
        for (std::size_t c = 0; c < w.table.columns.size(); ++c) {
          const double v = w.table.columns[c].values[b];
          if (c < 2)
            fmt::format_to(put, ",{}", static_cast<std::int64_t>(v));
          else
            fmt::format_to(put, ",{}", v);
        }
        out.push_back('\n');
      }
  return fmt::to_string(out);
}

}  // namespace macromd
