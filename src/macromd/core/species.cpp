#include "macromd/core/species.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

void require_positive(double value, const std::string& what, const std::string& owner) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(fmt::format("{}: {} must be a positive number, got {}", owner, what, value));
}

}  // namespace

PairTable::PairTable(std::vector<Species> species, double cutoff_factor)
    : species_(std::move(species)) {
  if (species_.empty()) throw InputError("at least one species is needed");
  require_positive(cutoff_factor, "cutoff factor", "pair table");
  for (const Species& s : species_) {
    const std::string owner = fmt::format("species '{}'", s.name);
    require_positive(s.mass, "mass", owner);
    require_positive(s.epsilon, "epsilon", owner);
    require_positive(s.sigma, "sigma", owner);
  }
  const std::size_t n = species_.size();
  pairs_.resize(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      PairParams& p = pairs_[a * n + b];
      p.sigma = 0.5 * (species_[a].sigma + species_[b].sigma);
      p.epsilon = std::sqrt(species_[a].epsilon * species_[b].epsilon);
      p.cutoff = cutoff_factor * p.sigma;
    }
  }
}

void PairTable::set(int a, int b, const PairParams& p) {
  const int n = size();
  if (a < 0 || b < 0 || a >= n || b >= n)
    throw InputError(fmt::format("pair ({}, {}) names a species that does not exist", a, b));
  const std::string owner = fmt::format("pair '{}'-'{}'", species_[a].name, species_[b].name);
  require_positive(p.epsilon, "epsilon", owner);
  require_positive(p.sigma, "sigma", owner);
  if (!(p.cutoff >= 0.0) || !std::isfinite(p.cutoff))
    throw InputError(fmt::format("{}: cutoff must be a number >= 0, got {}", owner, p.cutoff));
  pairs_[static_cast<std::size_t>(a) * n + b] = p;
  pairs_[static_cast<std::size_t>(b) * n + a] = p;
}

double PairTable::max_cutoff() const {
  double rc = 0.0;
  for (const PairParams& p : pairs_) rc = std::max(rc, p.cutoff);
  return rc;
}

int PairTable::find(const std::string& name) const {
  for (int s = 0; s < size(); ++s)
    if (species_[s].name == name) return s;
  return -1;
}

}  // namespace macromd
