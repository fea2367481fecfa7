#pragma once
// Macroscopic units: the map between the engine's reduced units and SI (paper Eq. 27-30).
//
// The engine works in units of a reference species, sigma = epsilon = m = 1. A UnitSystem says
// what those are in SI, and with them every other unit:
//   length       sigma                      [m]
//   energy       epsilon                    [J]
//   mass         m                          [kg]
//   velocity     v_T = sqrt(epsilon / m)    [m/s]   (the paper's v_T: time tau to pass sigma)
//   time         tau = sigma / v_T = sigma sqrt(m / epsilon)   [s]
//   force        epsilon / sigma            [N]
//   temperature  epsilon / k_B              [K]
//   pressure     epsilon / sigma^3 in 3D; in 2D a particle stands for a column of material of
//                `thickness` h (m) out of the plane, so epsilon / (sigma^2 h)   [Pa]
//   mass density m / sigma^3 in 3D, m / (sigma^2 h) in 2D   [kg/m^3]
//
// derive_units() finds sigma, m and epsilon from a macroscopic description (docs/units.md):
// the real spacing of a body's particles gives sigma, the material density gives the particle
// mass, and a sound speed or Young's modulus gives epsilon by matching the reduced value of the
// body's Lennard-Jones lattice (analysis/lattice_elasticity.hpp computes those).
#include <optional>
#include <string>

namespace macromd {

inline constexpr double kBoltzmann = 1.380649e-23;  // J/K, exact (SI 2019)

struct UnitSystem {
  int dimension = 2;
  double sigma = 1.0;      // m
  double epsilon = 1.0;    // J
  double mass = 1.0;       // kg
  double thickness = 1.0;  // m, 2D only: the out-of-plane depth a particle stands for

  [[nodiscard]] double velocity() const;  // v_T, m/s
  [[nodiscard]] double time() const;      // tau, s
  [[nodiscard]] double force() const;     // N
  [[nodiscard]] double energy() const { return epsilon; }
  [[nodiscard]] double temperature() const;   // K
  [[nodiscard]] double pressure() const;      // Pa (stress, elastic moduli)
  [[nodiscard]] double mass_density() const;  // kg/m^3
};

// What a macroscopic description gives, in SI, with the reduced values it is matched to.
struct MaterialMatch {
  int dimension = 2;
  double spacing_si = 0.0;       // m: the real nearest-neighbour distance of the body
  double spacing_reduced = 0.0;  // the same in sigma (the body's lattice spacing)
  double volume_reduced = 0.0;   // sigma^D per particle of the body (area in 2D)
  double particle_mass = 1.0;    // the body's species mass, in reduced m
  double density_si = 0.0;       // kg/m^3
  // Exactly one of the two, in SI, with the body's lattice value in reduced units.
  std::optional<double> sound_speed_si;     // m/s
  std::optional<double> youngs_modulus_si;  // Pa
  double sound_speed_reduced = 0.0;         // sigma / tau
  double youngs_modulus_reduced = 0.0;      // epsilon / sigma^D
  std::optional<double> thickness_si;       // 2D: m; default: spacing_si
};

// sigma = spacing_si / spacing_reduced; m from density_si times the real volume per particle
// (volume_reduced sigma^D, times the thickness in 2D) over particle_mass; epsilon from
//   sound speed:     c_si = c_reduced v_T         ->  epsilon = m (c_si / c_reduced)^2
//   Young's modulus: E_si = E_reduced * pressure  ->  epsilon = E_si sigma^3 / E_reduced (3D),
//                                                     E_si sigma^2 h / E_reduced (2D).
// Throws std::invalid_argument when a value is not positive and finite or neither or both
// of the sound speed and modulus are given (the scenario parser reports these to the user).
[[nodiscard]] UnitSystem derive_units(const MaterialMatch& match);

// `value` in `unit` with an SI prefix chosen so that the number is in [1, 1000): "1.25 ms",
// "3.2 µm", "70 GPa", "36.5 µg" for kg; `digits` significant digits. Zero, non-finite values,
// kelvin, powers and quotients other than m/s ("1.353e-11 m^3", "2700 kg/m^3") take no prefix.
[[nodiscard]] std::string format_si(double value, const std::string& unit, int digits = 4);

}  // namespace macromd
