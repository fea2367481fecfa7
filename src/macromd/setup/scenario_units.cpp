#include "macromd/setup/scenario_units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "macromd/scene/shape.hpp"
#include "macromd/setup/build_model.hpp"

namespace macromd {
namespace {

// The body's extent along each axis, from its shape's bounding box.
template <int D>
std::vector<double> shape_extent(const ShapeSpec& spec) {
  const Bounds<D> b = make_shape<D>(spec)->bounds();
  std::vector<double> out;
  for (int d = 0; d < D; ++d) out.push_back(b.hi[d] - b.lo[d]);
  return out;
}

// Nearest-neighbour distance of a hex (2D) or fcc (3D) lattice from its spacing or density:
// hex rho = 2 / (sqrt3 s^2); fcc rho = 4 / (s sqrt2)^3.
double lattice_spacing(const LatticeSpec& lattice, int dimension) {
  if (lattice.spacing) return *lattice.spacing;
  const double rho = *lattice.density;
  return dimension == 2 ? std::sqrt(2.0 / (std::sqrt(3.0) * rho))
                        : std::cbrt(4.0 / rho) / std::sqrt(2.0);
}

UnitsReport derive(const Scenario& scenario, const UnitsSection& u) {
  const int dim = scenario.simulation.dimension;
  const BodySection* body = nullptr;
  for (const BodySection& b : scenario.bodies)
    if (b.name == u.body) body = &b;
  if (body == nullptr || !body->lattice || !body->shape)  // the parser makes sure of these
    throw InputError(fmt::format("units.body: no crystal body '{}'", u.body), u.origin.of("body"));
  const int species = [&] {
    for (std::size_t i = 0; i < scenario.species.size(); ++i)
      if (scenario.species[i].name == body->species) return static_cast<int>(i);
    return 0;
  }();
  const PairTable pairs = make_pair_table(scenario);
  const PairParams& pair = pairs(species, species);
  const LatticeKind kind = dim == 2 ? LatticeKind::kHex : LatticeKind::kFcc;

  UnitsReport report;
  report.derived = true;
  report.body = body->name;
  report.species = body->species;
  report.body_spacing = lattice_spacing(*body->lattice, dim);
  try {
    report.zero_pressure_spacing = zero_pressure_spacing(kind, pair);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("units: body '{}': {}", body->name, e.what()), u.origin.of("body"),
                     "a material is matched on a crystal that holds together");
  }
  report.crystal =
      lattice_elasticity(kind, report.zero_pressure_spacing, pair, pairs.mass(species));

  MaterialMatch match;
  match.dimension = dim;
  match.spacing_reduced = report.body_spacing;
  match.volume_reduced =
      report.crystal.volume * std::pow(report.body_spacing / report.zero_pressure_spacing, dim);
  match.particle_mass = pairs.mass(species);
  match.density_si = *u.density;
  match.thickness_si = u.thickness;
  match.sound_speed_reduced = report.crystal.sound_speed();
  match.youngs_modulus_reduced = report.crystal.youngs_modulus();
  if (u.sound_speed) {
    match.sound_speed_si = u.sound_speed;
    report.matched = "sound speed";
    report.matched_si = *u.sound_speed;
    report.matched_reduced = match.sound_speed_reduced;
  } else {
    match.youngs_modulus_si = u.youngs_modulus;
    report.matched = "Young's modulus";
    report.matched_si = *u.youngs_modulus;
    report.matched_reduced = match.youngs_modulus_reduced;
  }

  if (u.spacing) {
    match.spacing_si = *u.spacing;
  } else {
    const std::vector<double> extent =
        dim == 2 ? shape_extent<2>(*body->shape) : shape_extent<3>(*body->shape);
    for (double e : extent)
      if (!std::isfinite(e))
        throw InputError(
            fmt::format("units.size: body '{}' is unbounded, it has no size", body->name),
            u.origin.of("size"), "give units.spacing, the real particle spacing");
    report.body_extent = extent[0];
    const double sigma = u.size[0] / extent[0];
    for (std::size_t d = 1; d < u.size.size(); ++d) {
      const double other = u.size[d] / extent[d];
      if (std::abs(other - sigma) > 1e-6 * sigma)
        throw InputError(
            fmt::format("units.size: inconsistent with body '{}': {} m along x is {} m per "
                        "sigma, {} m along axis {} is {} m per sigma",
                        body->name, u.size[0], sigma, u.size[d], d, other),
            u.origin.of("size"),
            fmt::format("the body is {} sigma along x; give one size, or sizes in the body's "
                        "proportions",
                        extent[0]));
    }
    match.spacing_si = sigma * report.body_spacing;
  }
  report.spacing_si = match.spacing_si;
  report.units = derive_units(match);
  report.particle_mass_si = report.units.mass * match.particle_mass;
  report.density_si = *u.density;
  report.volume_si = report.particle_mass_si / report.density_si;
  return report;
}

}  // namespace

std::optional<UnitsReport> scenario_units(const Scenario& scenario) {
  if (!scenario.units) return std::nullopt;
  const UnitsSection& u = *scenario.units;
  if (!u.direct()) return derive(scenario, u);
  UnitsReport report;
  report.units.dimension = scenario.simulation.dimension;
  report.units.sigma = *u.sigma;
  report.units.epsilon = *u.epsilon;
  report.units.mass = *u.mass;
  report.units.thickness = u.thickness.value_or(*u.sigma);
  return report;
}

}  // namespace macromd
