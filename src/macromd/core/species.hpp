#pragma once
// Species (kinds of quasi-particle) and the table of Lennard-Jones parameters per species pair.
// In reduced units the reference species has sigma = epsilon = m = 1 (paper Eq. 29-30).
// Unlisted pairs are mixed by the Lorentz-Berthelot rules
//   sigma_ab = (sigma_a + sigma_b) / 2,   epsilon_ab = sqrt(epsilon_a epsilon_b),
// and every pair can be overridden. The cutoff of a mixed pair is cutoff_factor * sigma_ab.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace macromd {

struct Species {
  std::string name;
  double mass = 1.0;
  double epsilon = 1.0;  // default well depth for mixing
  double sigma = 1.0;    // default size for mixing
};

// One species pair's interaction: which pair potential (a name of force/potentials.hpp) and its
// resolved parameters. epsilon and sigma are the pair's energy and size for every potential
// (the mixed values unless the potential sets them): contacts, start distances and pictures
// use them. `coefficients` holds the potential's other parameters by name (mie: n, m; morse:
// d0, alpha, r0).
struct PairParams {
  double epsilon = 1.0;
  double sigma = 1.0;
  double cutoff = 2.5;  // absolute, in reduced length units; 0 for "none"
  std::string potential = "lj";
  std::vector<std::pair<std::string, double>> coefficients{};

  // The coefficient called `name` (0 when absent: the potential's schema makes sure it is not).
  [[nodiscard]] double coefficient(std::string_view name) const {
    for (const auto& [key, value] : coefficients)
      if (key == name) return value;
    return 0.0;
  }
};

class PairTable {
 public:
  PairTable() = default;
  // Mixes every pair from the species' own parameters; throws InputError on a species with a
  // mass, epsilon or sigma that is not positive, or a non-positive cutoff factor.
  explicit PairTable(std::vector<Species> species, double cutoff_factor = 2.5);

  // Overrides one pair (both orders); throws InputError on a non-positive epsilon or sigma, or
  // a negative cutoff.
  void set(int a, int b, const PairParams& p);

  [[nodiscard]] const PairParams& operator()(int a, int b) const {
    return pairs_[static_cast<std::size_t>(a) * species_.size() + b];
  }
  [[nodiscard]] int size() const { return static_cast<int>(species_.size()); }
  [[nodiscard]] const std::vector<Species>& species() const { return species_; }
  [[nodiscard]] double mass(int s) const { return species_[s].mass; }
  [[nodiscard]] double max_cutoff() const;
  // Index of the species called `name`, or -1.
  [[nodiscard]] int find(const std::string& name) const;

 private:
  std::vector<Species> species_;
  std::vector<PairParams> pairs_;  // size() x size(), symmetric
};

}  // namespace macromd
