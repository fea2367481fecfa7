// Physics of gravity, drag and springs against exact solutions, through the whole engine
// (Simulation: leap-frog, neighbour list, force field):
//   free fall           x = x0 + v0 t + g t^2 / 2, exact in leap-frog for a constant force;
//   drag                v = v0 exp(-gamma t / m), to first order in dt (half-step velocity);
//   harmonic dimer      period 2 pi sqrt(mu / k);
//   spring network      total energy conserved without damping, decreasing with it;
//   breaking            at the first step whose strain exceeds break_strain, not before;
//   LJ exclusion        a bonded dimer feels only -k (r - r0), to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "macromd/engine/simulation.hpp"
#include "macromd/force/bond_force.hpp"
#include "macromd/force/drag.hpp"
#include "macromd/force/gravity.hpp"
#include "macromd/force/lennard_jones.hpp"
#include "macromd/force/pair_force.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/scene/bonds.hpp"

namespace macromd {
namespace {

// An open 2D box [lo, hi)^2 with species a (m = 1) and b (m = 3).
System<2> open_box(double lo, double hi) {
  System<2> s;
  s.box.lo = {{lo, lo}};
  s.box.hi = {{hi, hi}};
  s.box.boundary = {Boundary::kOpen, Boundary::kOpen};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 3.0, 1.0, 1.0}});
  return s;
}

template <int D>
std::size_t index_of(const System<D>& s, std::int64_t id) {
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    if (s.particles.id[i] == id) return i;
  ADD_FAILURE() << "no particle " << id;
  return 0;
}

template <int D>
Vec<D> position_of(const Simulation<D>& sim, std::int64_t id) {
  return sim.system().particles.position(index_of(sim.system(), id));
}

Bond spring(std::int64_t a, std::int64_t b, double r0, double k, double c = 0.0) {
  Bond bond;
  bond.a = a;
  bond.b = b;
  bond.rest_length = r0;
  bond.stiffness = k;
  bond.damping = c;
  return bond;
}

EngineSettings with_dt(double dt) {
  EngineSettings e;
  e.dt = dt;
  return e;
}

TEST(FreeFall, FollowsTheParabolaToRoundOffOver1000Steps) {
  System<2> s = open_box(-10.0, 10.0);
  const Vec<2> x0a{{0.1, 0.2}}, v0a{{0.2, 0.5}}, x0b{{-3.0, 1.0}}, v0b{{-0.4, 1.5}};
  s.particles.add(x0a, v0a, 0, 1);
  s.particles.add(x0b, v0b, 1, 2);  // three times heavier: the same fall
  const Vec<2> g{{0.3, -1.7}};
  ForceField<2> forces;
  forces.add(std::make_unique<Gravity<2>>(g, Selection{}));
  const double dt = 0.001;
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(dt));
  sim.setup();
  double worst = 0.0, worst_v = 0.0;
  for (int n = 1; n <= 1000; ++n) {
    sim.run(1);
    const double t = n * dt;
    const auto v = sim.whole_step_velocities();
    for (const auto& [id, x0, v0] : {std::tuple{1, x0a, v0a}, std::tuple{2, x0b, v0b}}) {
      const Vec<2> exact = x0 + v0 * t + 0.5 * t * t * g;
      const Vec<2> x = position_of(sim, id);
      worst = std::max(worst, norm(x - exact) / norm(exact));
      const std::size_t i = index_of(sim.system(), id);
      const Vec<2> u{{v[0][i], v[1][i]}};
      worst_v = std::max(worst_v, norm(u - (v0 + t * g)) / norm(v0 + t * g));
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_v, 1e-12);
  // And it did fall: y(1) = 0.2 + 0.5 - 0.85.
  EXPECT_NEAR(position_of(sim, 1)[1], -0.15, 1e-12);
}

TEST(Drag, VelocityDecaysExponentiallyToFirstOrderInTheTimestep) {
  System<2> s = open_box(0.0, 100.0);
  const Vec<2> v0{{1.0, -0.5}};
  s.particles.add({{50.0, 50.0}}, v0, 0, 1);  // m = 1
  s.particles.add({{30.0, 30.0}}, v0, 1, 2);  // m = 3
  const double gamma = 0.1, dt = 0.001;
  const int steps = 10000;  // t = 10: v falls to e^-1 (m = 1) and e^-1/3 (m = 3)
  ForceField<2> forces;
  forces.add(std::make_unique<Drag<2>>(gamma, Selection{}));
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(dt));
  sim.setup();
  sim.run(steps);
  const auto v = sim.whole_step_velocities();
  for (const auto& [id, m] : {std::pair{1, 1.0}, std::pair{2, 3.0}}) {
    const std::size_t i = index_of(sim.system(), id);
    const double t = steps * dt, x = gamma * dt / m;
    // F(n) = -gamma v(n - 1/2) multiplies v by (1 - x) per step instead of exp(-x): the
    // relative error after t is about (gamma t / m) x / 2 = 5e-5 (m = 1), which 1e-4 allows
    // and a wrong rate (gamma t instead of gamma t / m, say) does not.
    const double exact = std::exp(-gamma * t / m);
    // Discrete solution: F(0) = -gamma v0 makes v(-1/2) = v0 (1 + x/2) and v(1/2) = v0 (1 -
    // x/2); then v(n + 1/2) = v(n - 1/2) (1 - x), and the whole-step v(n) = v(n - 1/2) (1 - x/2).
    const double discrete = (1.0 - 0.5 * x) * std::pow(1.0 - x, steps - 1) * (1.0 - 0.5 * x);
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(v[d][i] / v0[d], exact, 1e-4 * exact) << "particle " << id;
      EXPECT_NEAR(v[d][i] / v0[d], discrete, 1e-12) << "particle " << id;
    }
  }
}

// The spring's extension r - r0 of a dimer at every step.
std::vector<double> dimer_extension(bool with_lj, double dt, int steps, double k, double r0) {
  System<2> s = open_box(0.0, 30.0);
  const Vec<2> u{{0.6, 0.8}};
  s.particles.add({{10.0, 10.0}}, {}, 0, 1);                        // m = 1
  s.particles.add(Vec<2>{{10.0, 10.0}} + 1.04 * r0 * u, {}, 1, 2);  // m = 3: mu = 3/4
  s.bonds.push_back(spring(1, 2, r0, k));
  ForceField<2> forces;
  if (with_lj) forces.add(std::make_unique<PairForce<2, LennardJones>>(s.pairs));
  forces.add(with_lj ? std::make_unique<BondForce<2>>(s.pairs) : std::make_unique<BondForce<2>>());
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(dt));
  sim.setup();
  std::vector<double> extension;
  for (int n = 0; n <= steps; ++n) {
    if (n > 0) sim.run(1);
    const Vec<2> d = position_of(sim, 1) - position_of(sim, 2);
    const double r = norm(d);
    extension.push_back(r - r0);
    if (with_lj) {  // only the spring acts: F_1 = -k (r - r0) d / r
      const std::size_t i = index_of(sim.system(), 1);
      const Vec<2> f = sim.system().particles.force(i);
      const Vec<2> spring_force = -k * (r - r0) / r * d;
      EXPECT_LT(norm(f - spring_force), 1e-12) << "step " << n;
    }
  }
  return extension;
}

// Period from the first and last zero crossings (linear interpolation between steps).
double period_of(const std::vector<double>& e, double dt) {
  std::vector<double> crossings;
  for (std::size_t n = 1; n < e.size(); ++n)
    if ((e[n - 1] > 0) != (e[n] > 0))
      crossings.push_back((static_cast<double>(n) - 1.0 + e[n - 1] / (e[n - 1] - e[n])) * dt);
  EXPECT_GE(crossings.size(), 10u);
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(HarmonicDimer, OscillatesWithPeriodTwoPiSqrtMuOverK) {
  const double k = 50.0, r0 = 1.0, mu = 1.0 * 3.0 / (1.0 + 3.0), dt = 0.001;
  const double period = 2.0 * std::numbers::pi * std::sqrt(mu / k);  // 0.7695
  const std::vector<double> e = dimer_extension(false, dt, 8000, k, r0);
  // Leap-frog's period differs by (omega dt)^2 / 24 = 3e-6 here.
  EXPECT_NEAR(period_of(e, dt), period, 1e-4 * period);
  // The amplitude stays the initial stretch: nothing damps.
  EXPECT_NEAR(*std::max_element(e.begin(), e.end()), 0.04, 1e-4);
}

TEST(HarmonicDimer, BondedPartnersFeelOnlyTheSpringUnderLennardJones) {
  // r around 1.1 +- 0.05, well inside the LJ cutoff: unexcluded, LJ would double the force.
  const double k = 50.0, r0 = 1.1, mu = 0.75, dt = 0.001;
  const std::vector<double> e = dimer_extension(true, dt, 8000, k, r0);
  const double period = 2.0 * std::numbers::pi * std::sqrt(mu / k);
  EXPECT_NEAR(period_of(e, dt), period, 1e-4 * period);
}

// A hex patch of 61 particles with springs to their nearest neighbours and random velocities.
System<2> spring_network(double damping) {
  System<2> s = open_box(0.0, 40.0);
  std::mt19937_64 gen(11);
  std::normal_distribution<double> velocity(0.0, 0.3);
  std::int64_t id = 1;
  for (int j = -4; j <= 4; ++j)
    for (int i = -4; i <= 4; ++i) {
      if (std::abs(i + j) > 4) continue;
      const Vec<2> r{{20.0 + i + 0.5 * j, 20.0 + std::sqrt(3.0) / 2.0 * j}};
      s.particles.add(r, {{velocity(gen), velocity(gen)}}, static_cast<int>(id % 2), id);
      ++id;
    }
  s.bonds = bond_neighbours(s.particles, 0, s.particles.n_local(), s.box, 1.2,
                            spring(0, 0, 0.0, 50.0, damping));
  return s;
}

std::vector<Thermo<2>> run_network(double damping, double dt, int steps) {
  System<2> s = spring_network(damping);
  EXPECT_EQ(s.particles.n_local(), 61u);
  EXPECT_EQ(s.bonds.size(), 156u);  // 3 per particle, less the edges
  ForceField<2> forces;
  forces.add(std::make_unique<BondForce<2>>());
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(dt));
  auto log = std::make_unique<ThermoLog<2>>(100, "", nullptr);
  const ThermoLog<2>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(steps);
  return thermo->history();
}

TEST(SpringNetwork, ConservesEnergyWithoutDampingAndLosesItWith) {
  const auto free = run_network(0.0, 0.002, 20000);
  const double e0 = free.front().total_energy;
  double worst = 0.0;
  for (const auto& t : free) worst = std::max(worst, std::abs(t.total_energy - e0));
  // Leap-frog's energy error is O((omega dt)^2) and bounded; measured 4e-5 here.
  EXPECT_LT(worst / e0, 1e-4) << "E(0) = " << e0;
  // The springs took part: some of the energy was potential at some point.
  double most_potential = 0.0;
  for (const auto& t : free) most_potential = std::max(most_potential, t.potential_energy);
  EXPECT_GT(most_potential, 0.2 * e0);

  const auto damped = run_network(0.5, 0.002, 20000);
  for (std::size_t n = 1; n < damped.size(); ++n)
    EXPECT_LE(damped[n].total_energy, damped[n - 1].total_energy * (1.0 + 1e-3)) << n;
  EXPECT_LT(damped.back().total_energy, 0.2 * damped.front().total_energy);
  // Internal damping leaves the centre-of-mass motion alone: momentum is conserved.
  for (int d = 0; d < 2; ++d)
    EXPECT_NEAR(damped.back().momentum[d], damped.front().momentum[d], 1e-10);
}

TEST(Breaking, ABondPulledApartBreaksAtTheFirstStepBeyondItsStrain) {
  System<2> s = open_box(0.0, 30.0);
  s.groups.clear();
  Group<2> anchor, puller;
  anchor.name = "anchor";
  anchor.motion = Motion::kFixed;
  puller.name = "puller";
  puller.motion = Motion::kKinematic;
  puller.velocity = {{0.1, 0.0}};
  s.groups = {anchor, puller};
  s.particles.add({{10.0, 10.0}}, {}, 0, 1, 0);
  s.particles.add({{11.0, 10.0}}, {{0.1, 0.0}}, 0, 2, 1);
  Bond bond = spring(1, 2, 1.0, 20.0);
  // The stretch grows by 0.1 x 0.01 = 0.001 per step: 0.100 after step 100, 0.101 after 101.
  bond.break_strain = 0.1005;
  s.bonds.push_back(bond);
  ForceField<2> forces;
  forces.add(std::make_unique<BondForce<2>>());
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(0.01));
  sim.setup();
  for (int n = 1; n <= 150; ++n) {
    sim.run(1);
    const bool broken = sim.system().bonds[0].broken;
    ASSERT_EQ(broken, n >= 101) << "step " << n;
    ASSERT_EQ(sim.system().broken_bonds(), n >= 101 ? 1u : 0u);
    const double f = sim.system().particles.f[0][index_of(sim.system(), 1)];
    if (!broken) {
      EXPECT_NEAR(f, 20.0 * 0.001 * n, 1e-9) << "step " << n;  // the anchor is pulled
    } else {
      EXPECT_EQ(f, 0.0) << "step " << n;
    }
  }
}

TEST(Breaking, AFlyingApartDimerBreaksExactlyWhenItsStrainFirstExceedsTheLimit) {
  System<2> s = open_box(0.0, 30.0);
  s.particles.add({{10.0, 10.0}}, {{-0.7, 0.0}}, 0, 1);
  s.particles.add({{11.0, 10.0}}, {{0.7, 0.0}}, 0, 2);
  // Amplitude v_rel / omega = 1.4 / sqrt(10 / 0.5) = 0.31 > 0.25: it breaks near t = 0.19.
  Bond bond = spring(1, 2, 1.0, 10.0);
  bond.break_strain = 0.25;
  s.bonds.push_back(bond);
  ForceField<2> forces;
  forces.add(std::make_unique<BondForce<2>>());
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(0.002));
  sim.setup();
  double previous_strain = 0.0;
  int broke_at = -1;
  for (int n = 1; n <= 1000 && broke_at < 0; ++n) {
    sim.run(1);
    const double strain = norm(position_of(sim, 1) - position_of(sim, 2)) - 1.0;
    if (sim.system().bonds[0].broken) {
      broke_at = n;
      EXPECT_GT(strain, 0.25);
      EXPECT_LE(previous_strain, 0.25);
    }
    previous_strain = strain;
  }
  const double t_break = std::asin(0.25 / (1.4 / std::sqrt(20.0))) / std::sqrt(20.0);
  EXPECT_NEAR(broke_at * 0.002, t_break, 0.004);
}

TEST(GravityAndSprings, CentreOfMassOfAFreeSheetFallsWithG) {
  System<2> s = open_box(0.0, 200.0);
  std::mt19937_64 gen(5);
  std::normal_distribution<double> thermal(0.0, 0.2);
  std::int64_t id = 1;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 10; ++i, ++id)
      s.particles.add({{50.0 + i, 150.0 + j}}, {{0.3 + thermal(gen), thermal(gen)}},
                      static_cast<int>(id % 2), id);
  Bond proto = spring(0, 0, 0.0, 100.0, 1.0);
  s.bonds = bond_neighbours(s.particles, 0, 30, s.box, 1.5, proto);
  ASSERT_EQ(s.bonds.size(), 10u * 2 + 9u * 3 + 2u * 9 * 2);
  double mass = 0.0;
  Vec<2> x0{}, p0{};
  for (std::size_t i = 0; i < 30; ++i) {
    const double m = s.pairs.mass(s.particles.species[i]);
    mass += m;
    x0 += m * s.particles.position(i);
    p0 += m * s.particles.velocity(i);
  }
  x0 *= 1.0 / mass;
  const Vec<2> v0 = (1.0 / mass) * p0;
  const Vec<2> g{{0.0, -1.0}};
  ForceField<2> forces;
  forces.add(std::make_unique<PairForce<2, LennardJones>>(s.pairs));
  forces.add(std::make_unique<BondForce<2>>(s.pairs));
  forces.add(std::make_unique<Gravity<2>>(g, Selection{}));
  const double dt = 0.002;
  Simulation<2> sim(std::move(s), std::move(forces), with_dt(dt));
  sim.setup();
  for (int block = 1; block <= 10; ++block) {
    sim.run(500);  // to t = 10: a fall of 50
    const double t = block * 500 * dt;
    Vec<2> x{};
    const auto& p = sim.system().particles;
    for (std::size_t i = 0; i < p.n_local(); ++i)
      x += sim.system().pairs.mass(p.species[i]) * p.position(i);
    x *= 1.0 / mass;
    const Vec<2> fall = x0 + v0 * t + 0.5 * t * t * g;
    EXPECT_LT(norm(x - fall), 1e-9 * norm(fall - x0)) << "t = " << t;
  }
}

}  // namespace
}  // namespace macromd
