#include "macromd/analysis/field_statistics.hpp"

#include <fmt/format.h>

#include <cmath>

#include "macromd/core/error.hpp"

namespace macromd {

FieldSpread field_spread(std::span<const FieldData> replicas) {
  if (replicas.size() < 2)
    throw InputError(fmt::format("a spread needs at least 2 replicas, got {}", replicas.size()));
  const FieldData& first = replicas.front();
  for (const FieldData& g : replicas)
    if (g.dimension != first.dimension || g.cells != first.cells || g.lo != first.lo ||
        g.hi != first.hi)
      throw InputError(
          fmt::format("replica fields {} and {} are on different grids", first.source, g.source));
  std::vector<std::string> fields;
  for (const std::string& f : first.field_names()) {
    bool everywhere = true;
    for (const FieldData& g : replicas) everywhere = everywhere && g.column_index(f) >= 0;
    if (everywhere) fields.push_back(f);
  }

  // Geometry and metadata of the first replica; cell centres from it too.
  FieldData base = first;
  base.columns.clear();
  base.values.clear();
  base.meta["replicas"] = fmt::format("{}", replicas.size());
  const std::size_t n = first.cell_count();
  std::vector<std::string> centre = {"x", "y", "z"};
  centre.resize(static_cast<std::size_t>(first.dimension));
  for (const std::string& c : centre)
    if (first.column_index(c) >= 0) {
      base.columns.push_back(c);
      base.values.push_back(first.column(c));
    }
  std::vector<double> samples(n, 0.0), valid(n, 1.0);
  for (const FieldData& g : replicas)
    for (std::size_t k = 0; k < n; ++k) {
      if (g.column_index("samples") >= 0) samples[k] += g.column("samples")[k];
      if (!g.valid(k)) valid[k] = 0.0;
    }
  base.samples = 0;
  for (const FieldData& g : replicas) base.samples += g.samples;
  base.columns.push_back("samples");
  base.values.push_back(samples);
  base.columns.push_back("valid");
  base.values.push_back(valid);

  FieldSpread out{base, base};
  const double count = static_cast<double>(replicas.size());
  for (const std::string& f : fields) {
    std::vector<double> mean(n, std::nan("")), spread(n, std::nan(""));
    for (std::size_t k = 0; k < n; ++k) {
      if (valid[k] == 0.0) continue;
      // Offsets from the first replica: identical replicas give their value back exactly and a
      // spread of exactly 0.
      const double v0 = first.column(f)[k];
      double offset = 0.0;
      for (const FieldData& g : replicas) offset += g.column(f)[k] - v0;
      const double m = v0 + offset / count;
      double sq = 0.0;
      for (const FieldData& g : replicas) sq += (g.column(f)[k] - m) * (g.column(f)[k] - m);
      mean[k] = m;
      spread[k] = std::sqrt(sq / (count - 1.0));
    }
    out.mean.columns.push_back(f);
    out.mean.values.push_back(std::move(mean));
    out.std.columns.push_back(f);
    out.std.values.push_back(std::move(spread));
  }
  out.mean.meta["statistic"] = "mean";
  out.std.meta["statistic"] = "std";
  return out;
}

}  // namespace macromd
