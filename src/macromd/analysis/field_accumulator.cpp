#include "macromd/analysis/field_accumulator.hpp"

#include <limits>

namespace macromd {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kAxes[] = {"x", "y", "z"};

// Symmetric-tensor component names in the engine's order: xx, yy[, zz], xy[, xz, yz].
std::vector<std::string> tensor_components(int dimension) {
  std::vector<std::string> out;
  for (int a = 0; a < dimension; ++a) out.push_back(std::string(kAxes[a]) + kAxes[a]);
  for (int a = 0; a < dimension; ++a)
    for (int e = a + 1; e < dimension; ++e) out.push_back(std::string(kAxes[a]) + kAxes[e]);
  return out;
}

}  // namespace

std::vector<std::string> field_column_names(int dimension, const FieldSelection& select,
                                            const std::vector<std::string>& species) {
  std::vector<std::string> out;
  if (select.number_density) out.push_back("number_density");
  if (select.mass_density) out.push_back("mass_density");
  if (select.fractions)
    for (const auto& s : species) out.push_back("fraction." + s);
  if (select.velocity)
    for (int a = 0; a < dimension; ++a) out.push_back(std::string("velocity_") + kAxes[a]);
  if (select.temperature) out.push_back("temperature");
  if (select.pressure) {
    out.push_back("pressure");
    for (const auto& c : tensor_components(dimension)) out.push_back("pressure_" + c);
  }
  if (select.pe_density) out.push_back("pe_density");
  return out;
}

template <int D>
FieldAccumulator<D>::FieldAccumulator(std::size_t bins, int n_species)
    : bins_(bins),
      species_count_(bins * static_cast<std::size_t>(n_species)),
      n_species_(n_species) {}

template <int D>
void FieldAccumulator<D>::reset() {
  std::fill(bins_.begin(), bins_.end(), Bin{});
  std::fill(species_count_.begin(), species_count_.end(), 0);
  snapshots_ = 0;
}

template <int D>
FieldTable FieldAccumulator<D>::table(std::span<const double> volume, const FieldSelection& select,
                                      std::int64_t min_samples,
                                      const std::vector<std::string>& species_names) const {
  const std::size_t n = bins_.size();
  FieldTable t;
  t.rows = n;
  const auto names = field_column_names(D, select, species_names);
  t.columns.push_back({"samples", std::vector<double>(n)});
  t.columns.push_back({"valid", std::vector<double>(n)});
  for (const auto& name : names) t.columns.push_back({name, std::vector<double>(n, kNan)});

  const auto snapshots = static_cast<double>(snapshots_);
  std::vector<double> row;
  for (std::size_t b = 0; b < n; ++b) {
    const Bin& bin = bins_[b];
    const bool valid = bin.count > 0 && bin.count >= min_samples && snapshots_ > 0;
    t.columns[0].values[b] = static_cast<double>(bin.count);
    t.columns[1].values[b] = valid ? 1.0 : 0.0;
    if (!valid) continue;
    const double per_volume = 1.0 / (snapshots * volume[b]);
    const auto nf = static_cast<double>(bin.free_count);
    row.clear();
    if (select.number_density) row.push_back(static_cast<double>(bin.count) * per_volume);
    if (select.mass_density) row.push_back(bin.mass * per_volume);
    if (select.fractions)
      for (int s = 0; s < n_species_; ++s)
        row.push_back(static_cast<double>(species_count_[b * n_species_ + s]) /
                      static_cast<double>(bin.count));
    if (select.velocity)
      for (int d = 0; d < D; ++d) row.push_back(bin.free_count > 0 ? bin.mean[d] : kNan);
    if (select.temperature) {
      double trace = 0.0;
      for (int d = 0; d < D; ++d) trace += bin.m2[d];
      row.push_back(bin.free_count > 1 ? trace / (D * (nf - 1.0)) : kNan);
    }
    if (select.pressure) {
      // With fewer than two free samples there is no thermal motion to measure: virial only.
      const double kinetic = bin.free_count > 1 ? nf / (nf - 1.0) : 0.0;
      double p[kSym];
      double trace = 0.0;
      for (int c = 0; c < kSym; ++c) {
        p[c] = (kinetic * bin.m2[c] + bin.virial[c]) * per_volume;
        if (c < D) trace += p[c];
      }
      row.push_back(trace / D);
      for (int c = 0; c < kSym; ++c) row.push_back(p[c]);
    }
    if (select.pe_density) row.push_back(bin.pe * per_volume);
    for (std::size_t c = 0; c < row.size(); ++c) t.columns[2 + c].values[b] = row[c];
  }
  return t;
}

template class FieldAccumulator<2>;
template class FieldAccumulator<3>;

}  // namespace macromd
