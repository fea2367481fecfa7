#include "macromd/core/units.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace macromd {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("{} must be positive and finite, got {}", what, value));
}

}  // namespace

double UnitSystem::velocity() const { return std::sqrt(epsilon / mass); }
double UnitSystem::time() const { return sigma * std::sqrt(mass / epsilon); }
double UnitSystem::force() const { return epsilon / sigma; }
double UnitSystem::temperature() const { return epsilon / kBoltzmann; }

double UnitSystem::pressure() const {
  return dimension == 3 ? epsilon / (sigma * sigma * sigma) : epsilon / (sigma * sigma * thickness);
}

double UnitSystem::mass_density() const {
  return dimension == 3 ? mass / (sigma * sigma * sigma) : mass / (sigma * sigma * thickness);
}

UnitSystem derive_units(const MaterialMatch& match) {
  require_positive(match.spacing_si, "the real spacing");
  require_positive(match.spacing_reduced, "the reduced spacing");
  require_positive(match.volume_reduced, "the reduced volume per particle");
  require_positive(match.particle_mass, "the particle mass");
  require_positive(match.density_si, "the density");
  if (match.sound_speed_si.has_value() == match.youngs_modulus_si.has_value())
    throw std::invalid_argument("give exactly one of a sound speed and a Young's modulus");

  UnitSystem u;
  u.dimension = match.dimension;
  u.sigma = match.spacing_si / match.spacing_reduced;
  u.thickness = match.thickness_si.value_or(match.spacing_si);
  require_positive(u.thickness, "the thickness");
  // Real volume of one particle's share of the body, then its mass; m is the reduced unit.
  double volume = match.volume_reduced * u.sigma * u.sigma;
  volume *= match.dimension == 3 ? u.sigma : u.thickness;
  u.mass = match.density_si * volume / match.particle_mass;

  if (match.sound_speed_si) {
    require_positive(*match.sound_speed_si, "the sound speed");
    require_positive(match.sound_speed_reduced, "the reduced sound speed");
    const double v_t = *match.sound_speed_si / match.sound_speed_reduced;
    u.epsilon = u.mass * v_t * v_t;
  } else {
    require_positive(*match.youngs_modulus_si, "Young's modulus");
    require_positive(match.youngs_modulus_reduced, "the reduced Young's modulus");
    double volume_unit = u.sigma * u.sigma;  // sigma^3, or sigma^2 h in 2D
    volume_unit *= match.dimension == 3 ? u.sigma : u.thickness;
    u.epsilon = *match.youngs_modulus_si * volume_unit / match.youngs_modulus_reduced;
  }
  return u;
}

std::string format_si(double value, const std::string& unit, int digits) {
  // A prefix on a power ("pm^3") or a quotient's numerator but a base unit ("kkg/m^3") would
  // misread, so those, and kelvin (a temperature of 1e21 K reads better than 1.2 ZK), are
  // written in plain scientific notation; kilograms take their prefix on the gram.
  const bool plain = unit.find('^') != std::string::npos || unit == "K" ||
                     (unit.find('/') != std::string::npos && unit.rfind("m/", 0) != 0);
  if (value == 0.0 || !std::isfinite(value) || plain)
    return fmt::format("{:.{}g} {}", value, digits, unit);
  if (unit == "kg") return format_si(value * 1e3, "g", digits);
  static constexpr std::array<std::pair<int, const char*>, 17> kPrefixes = {{{24, "Y"},
                                                                             {21, "Z"},
                                                                             {18, "E"},
                                                                             {15, "P"},
                                                                             {12, "T"},
                                                                             {9, "G"},
                                                                             {6, "M"},
                                                                             {3, "k"},
                                                                             {0, ""},
                                                                             {-3, "m"},
                                                                             {-6, "µ"},
                                                                             {-9, "n"},
                                                                             {-12, "p"},
                                                                             {-15, "f"},
                                                                             {-18, "a"},
                                                                             {-21, "z"},
                                                                             {-24, "y"}}};
  // Round to the digits shown first, so that 999.96 with 4 digits reads "1 k", not "1000".
  const double rounded = std::stod(fmt::format("{:.{}e}", value, digits - 1));
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(rounded))));
  for (const auto& [power, prefix] : kPrefixes) {
    if (exponent >= power || power == -24)
      return fmt::format("{:.{}g} {}{}", rounded / std::pow(10.0, power), digits, prefix, unit);
  }
  return fmt::format("{:.{}g} {}", value, digits, unit);
}

}  // namespace macromd
