#pragma once
// Sums over a window of snapshots for a set of bins (grid cells, profile bins, probe spheres),
// turned into cell averages (docs/fields.md has every formula). With S snapshots, V the bin's
// volume (area in 2D), N the particle-samples in the bin over the window and, among them, N_f
// samples of free particles (fixed bodies and tools are kinematic: they carry no heat):
//   number density  N / (S V)                 mass density  sum m / (S V)
//   fraction.<s>    N_s / N                   pe density    sum e_i / (S V)
//   velocity        u = sum_f m v / sum_f m   (mass-weighted over the free samples)
//   temperature     T = sum_f m |v - u|^2 / (D (N_f - 1))   (k_B = 1; the window's mean
//                   velocity u is estimated from the same samples, which removes D of the
//                   D N_f degrees of freedom, so that T is unbiased for independent samples)
//   pressure tensor P_ab = [N_f / (N_f - 1) sum_f m (v-u)_a (v-u)_b + sum_i W_i,ab] / (S V),
//                   W_i the engine's per-particle virial (each pair's r (x) f split half to
//                   each partner); the kinetic factor makes tr(P_kin) / D = n_f T exactly;
//   pressure        tr(P) / D.
// The velocity moments are summed with Welford's weighted update (mean and co-moment), so that
// a system moving as a whole gives exactly zero temperature rather than a difference of large
// numbers.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "macromd/core/state_stream.hpp"
#include "macromd/core/system.hpp"
#include "macromd/observe/field_window.hpp"

namespace macromd {

template <int D>
class FieldAccumulator {
 public:
  FieldAccumulator(std::size_t bins, int n_species);

  void reset();
  // Starts a snapshot: the particles added until the next call belong to it.
  void begin_snapshot() { ++snapshots_; }
  // Adds owned particle i to bin b; `velocity` holds whole-step velocities. Per-particle energy
  // and virial must have been tallied at this step.
  void add(std::size_t b, const System<D>& system, const NoDeduce<Columns<D>>& velocity,
           std::size_t i) {
    Bin& bin = bins_[b];
    const auto& p = system.particles;
    const int s = p.species[i];
    const double m = system.pairs.mass(s);
    ++bin.count;
    ++species_count_[b * static_cast<std::size_t>(n_species_) + static_cast<std::size_t>(s)];
    bin.mass += m;
    bin.pe += p.pe[i];
    for (int c = 0; c < kSym; ++c) bin.virial[c] += p.virial[c][i];
    if (system.groups[p.group[i]].motion != Motion::kFree) return;
    ++bin.free_count;
    bin.free_mass += m;
    double delta[D];
    for (int d = 0; d < D; ++d) {
      delta[d] = velocity[d][i] - bin.mean[d];
      bin.mean[d] += delta[d] * (m / bin.free_mass);
    }
    // Weighted Welford: M2 += m (1 - m / W) delta delta^T, with W the mass including this one.
    const double w = m * (1.0 - m / bin.free_mass);
    int c = 0;
    for (int a = 0; a < D; ++a) bin.m2[c++] += w * delta[a] * delta[a];
    for (int a = 0; a < D; ++a)
      for (int e = a + 1; e < D; ++e) bin.m2[c++] += w * delta[a] * delta[e];
  }

  [[nodiscard]] std::int64_t snapshots() const { return snapshots_; }

  // The sums of the window in progress, as a checkpoint keeps them. read_state needs an
  // accumulator of the same bins and species.
  void write_state(StateWriter& out) const {
    out.tag("field sums");
    out.put_vector(bins_);
    out.put_vector(species_count_);
    out.put(snapshots_);
  }
  void read_state(StateReader& in) {
    in.expect("field sums");
    std::vector<Bin> bins = in.get_vector<Bin>();
    std::vector<std::int64_t> species_count = in.get_vector<std::int64_t>();
    if (bins.size() != bins_.size() || species_count.size() != species_count_.size())
      throw RunError("the saved field sums are over another grid");
    bins_ = std::move(bins);
    species_count_ = std::move(species_count);
    snapshots_ = in.get<std::int64_t>();
  }
  [[nodiscard]] std::size_t bins() const { return bins_.size(); }

  // The averages of every bin, bin b of volume volume[b]; bins with fewer than `min_samples`
  // particle-samples (or none) are invalid and their fields NaN.
  [[nodiscard]] FieldTable table(std::span<const double> volume, const FieldSelection& select,
                                 std::int64_t min_samples,
                                 const std::vector<std::string>& species_names) const;

 private:
  static constexpr int kSym = kSymComponents<D>;
  struct Bin {
    std::int64_t count = 0, free_count = 0;
    double mass = 0.0, free_mass = 0.0, pe = 0.0;
    double virial[kSym] = {};
    double mean[D] = {};
    double m2[kSym] = {};
  };
  std::vector<Bin> bins_;
  std::vector<std::int64_t> species_count_;  // bin-major
  int n_species_;
  std::int64_t snapshots_ = 0;
};

// The names of the columns `select` writes for `species` in D dimensions, after x,y[,z],
// samples and valid: the CSV contract's order.
[[nodiscard]] std::vector<std::string> field_column_names(int dimension,
                                                          const FieldSelection& select,
                                                          const std::vector<std::string>& species);

}  // namespace macromd
