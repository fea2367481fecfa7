// The SI map of the reduced units: round trips SI -> reduced -> SI, the derivation of sigma, m
// and epsilon from a macroscopic description, and the printing of SI values.
#include "macromd/core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace macromd {
namespace {

TEST(Units, DerivedUnitsFollowFromSigmaEpsilonAndMass) {
  UnitSystem u;
  u.dimension = 3;
  u.sigma = 3.4e-10;
  u.epsilon = 1.65e-21;
  u.mass = 6.63e-26;  // argon
  EXPECT_NEAR(u.time(), 3.4e-10 * std::sqrt(6.63e-26 / 1.65e-21), 1e-25);
  EXPECT_NEAR(u.time() / 2.1553e-12, 1.0, 1e-4);  // argon's tau, 2.16 ps
  EXPECT_DOUBLE_EQ(u.velocity() * u.time(), u.sigma);
  EXPECT_NEAR(u.temperature(), 119.5, 0.1);  // argon's epsilon / k_B
  EXPECT_DOUBLE_EQ(u.force(), u.epsilon / u.sigma);
  EXPECT_DOUBLE_EQ(u.pressure(), u.epsilon / std::pow(u.sigma, 3));
  u.dimension = 2;
  u.thickness = 2e-3;
  EXPECT_DOUBLE_EQ(u.pressure(), u.epsilon / (u.sigma * u.sigma * 2e-3));
  EXPECT_DOUBLE_EQ(u.mass_density(), u.mass / (u.sigma * u.sigma * 2e-3));
}

TEST(Units, SiToReducedToSiRoundTripsTo1e12) {
  UnitSystem u;
  u.sigma = 2.2321428571428573e-4;
  u.epsilon = 1.68e-2;
  u.mass = 3.654e-8;
  u.thickness = 2.5e-4;
  const double units[] = {u.sigma,   u.epsilon,    u.mass,          u.time(),        u.velocity(),
                          u.force(), u.pressure(), u.temperature(), u.mass_density()};
  for (double unit : units)
    for (double si : {1e-9, 0.1, 100.0, 7.3e12}) {
      const double reduced = si / unit;
      EXPECT_NEAR(reduced * unit, si, 1e-12 * si);
    }
}

MaterialMatch aluminium_slab() {
  MaterialMatch m;
  m.dimension = 2;
  m.spacing_si = 2.5e-4;
  m.spacing_reduced = 1.12;
  m.volume_reduced = std::sqrt(3.0) / 2.0 * 1.12 * 1.12;  // hex
  m.particle_mass = 1.0;
  m.density_si = 2700.0;
  m.sound_speed_si = 6420.0;
  m.sound_speed_reduced = 9.46631;
  m.youngs_modulus_reduced = 74.2217;
  return m;
}

// The macroscopic values come back from the derived units: spacing, density, sound speed.
TEST(Units, DerivationFromAMaterialRoundTrips) {
  const MaterialMatch m = aluminium_slab();
  const UnitSystem u = derive_units(m);
  EXPECT_NEAR(u.sigma * m.spacing_reduced, m.spacing_si, 1e-12 * m.spacing_si);
  EXPECT_DOUBLE_EQ(u.thickness, m.spacing_si);  // the default: one spacing deep
  const double particle_volume = m.volume_reduced * u.sigma * u.sigma * u.thickness;
  EXPECT_NEAR(u.mass * m.particle_mass / particle_volume, 2700.0, 1e-12 * 2700.0);
  EXPECT_NEAR(m.sound_speed_reduced * u.velocity(), 6420.0, 1e-12 * 6420.0);

  // Matching Young's modulus instead gives back that modulus.
  MaterialMatch e = m;
  e.sound_speed_si.reset();
  e.youngs_modulus_si = 70e9;
  e.thickness_si = 1e-3;
  const UnitSystem ue = derive_units(e);
  EXPECT_DOUBLE_EQ(ue.thickness, 1e-3);
  EXPECT_NEAR(e.youngs_modulus_reduced * ue.pressure(), 70e9, 1e-12 * 70e9);
  EXPECT_NEAR(ue.sigma, u.sigma, 1e-15);

  // 3D: no thickness, moduli per sigma^3.
  MaterialMatch c = e;
  c.dimension = 3;
  c.thickness_si.reset();
  c.volume_reduced = 1.12 * 1.12 * 1.12 / std::sqrt(2.0);
  const UnitSystem uc = derive_units(c);
  EXPECT_NEAR(c.youngs_modulus_reduced * uc.pressure(), 70e9, 1e-12 * 70e9);
  EXPECT_NEAR(uc.mass / (c.volume_reduced * std::pow(uc.sigma, 3)), 2700.0, 1e-9);
}

TEST(Units, DerivationRefusesMissingOrBothMatches) {
  MaterialMatch both = aluminium_slab();
  both.youngs_modulus_si = 70e9;
  EXPECT_THROW((void)derive_units(both), std::invalid_argument);
  MaterialMatch none = aluminium_slab();
  none.sound_speed_si.reset();
  EXPECT_THROW((void)derive_units(none), std::invalid_argument);
  MaterialMatch negative = aluminium_slab();
  negative.density_si = -1.0;
  EXPECT_THROW((void)derive_units(negative), std::invalid_argument);
}

TEST(Units, FormatSiPicksAPrefix) {
  EXPECT_EQ(format_si(2.2321e-4, "m"), "223.2 µm");
  EXPECT_EQ(format_si(6420.0, "m/s"), "6.42 km/s");
  EXPECT_EQ(format_si(70e9, "Pa"), "70 GPa");
  EXPECT_EQ(format_si(999.96, "s"), "1 ks");
  EXPECT_EQ(format_si(3.654e-8, "kg"), "36.54 µg");
  EXPECT_EQ(format_si(2700.0, "kg/m^3"), "2700 kg/m^3");
  EXPECT_EQ(format_si(1.353e-11, "m^3"), "1.353e-11 m^3");
  EXPECT_EQ(format_si(0.0, "s"), "0 s");
  EXPECT_EQ(format_si(1.5, "s"), "1.5 s");
}

}  // namespace
}  // namespace macromd
