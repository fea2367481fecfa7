#include "macromd/force/potentials.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

namespace macromd {
namespace {

std::optional<double> given_value(std::span<const std::pair<std::string, double>> given,
                                  std::string_view name) {
  for (const auto& [key, value] : given)
    if (key == name) return value;
  return std::nullopt;
}

template <class P>
PairParams resolve_as(std::span<const std::pair<std::string, double>> given,
                      const PairParams& mixed, double cutoff_factor, bool allow_short_cutoff) {
  PairParams out;
  out.potential = std::string(P::kName);
  out.epsilon = mixed.epsilon;
  out.sigma = mixed.sigma;
  out.cutoff = -1.0;  // not yet known: it may default to a multiple of the resolved sigma
  for (const ParameterSpec& spec : P::kParameters) {
    std::optional<double> value = given_value(given, spec.name);
    if (value) {
      if (!(*value > 0.0) || !std::isfinite(*value))
        throw ParameterError(std::string(spec.name), fmt::format("must be > 0, got {}", *value));
    } else {
      switch (spec.fallback) {
        case ParameterDefault::kRequired:
          throw ParameterError(std::string(spec.name),
                               fmt::format("missing required parameter '{}' of potential '{}' ({})",
                                           spec.name, P::kName, spec.meaning));
        case ParameterDefault::kMixedEpsilon:
          value = mixed.epsilon;
          break;
        case ParameterDefault::kMixedSigma:
          value = mixed.sigma;
          break;
        case ParameterDefault::kCutoffTimesSigma:
          break;  // below, once sigma is known
      }
    }
    if (spec.name == "epsilon") {
      out.epsilon = *value;
    } else if (spec.name == "sigma") {
      out.sigma = *value;
    } else if (spec.name == "cutoff") {
      out.cutoff = value ? *value : cutoff_factor * out.sigma;
    } else {
      out.coefficients.emplace_back(std::string(spec.name), *value);
    }
  }
  if (out.cutoff < 0.0) out.cutoff = P::fixed_cutoff(out);
  P::check(out);
  const double core = P::core_radius(out);
  if (out.cutoff < core && !allow_short_cutoff)
    throw ParameterError(
        "cutoff",
        fmt::format("cutoff {} lies inside the repulsive core of potential '{}' (shorter than "
                    "{}): the pair would feel no force where it repels",
                    out.cutoff, P::kName, core),
        "give a longer cutoff, or allow_short_cutoff = true if the cut is meant");
  return out;
}

}  // namespace

std::vector<std::string> potential_names() {
  std::vector<std::string> names;
  Potentials::for_each([&]<class P>() { names.emplace_back(P::kName); });
  return names;
}

bool is_potential(std::string_view name) {
  bool found = false;
  Potentials::for_each([&]<class P>() { found = found || P::kName == name; });
  return found;
}

std::span<const ParameterSpec> potential_parameters(std::string_view name) {
  std::span<const ParameterSpec> out;
  Potentials::for_each([&]<class P>() {
    if (P::kName == name) out = std::span<const ParameterSpec>(P::kParameters);
  });
  return out;
}

PairParams resolve_pair(std::string_view potential,
                        std::span<const std::pair<std::string, double>> given,
                        const PairParams& mixed, double cutoff_factor, bool allow_short_cutoff) {
  std::optional<PairParams> out;
  Potentials::for_each([&]<class P>() {
    if (P::kName == potential) out = resolve_as<P>(given, mixed, cutoff_factor, allow_short_cutoff);
  });
  if (!out) throw ParameterError("potential", fmt::format("unknown potential '{}'", potential));
  return *out;
}

std::string lammps_style(const PairParams& p) {
  std::string style;
  Potentials::for_each([&]<class P>() {
    if (P::kName == p.potential) style = std::string(P::kLammpsStyle);
  });
  return style;
}

std::string lammps_pair_coeff(const PairParams& p) {
  std::string out;
  Potentials::for_each([&]<class P>() {
    if (P::kName != p.potential) return;
    out = std::string(P::kLammpsStyle);
    for (const double c : P::lammps_coefficients(p)) out += fmt::format(" {:.17g}", c);
  });
  return out;
}

PairEvaluator::PairEvaluator(const PairTable& table) : n_species_(table.size()) {
  for (int a = 0; a < n_species_; ++a)
    for (int b = 0; b < n_species_; ++b) pairs_.push_back(Potentials::Mixed::prepare(table(a, b)));
}

}  // namespace macromd
