#pragma once
// Small systems shared by the tests: random configurations, engines with an LJ pair force, and
// a brute-force energy for finite-difference checks.
#include <cmath>
#include <memory>
#include <random>

#include "macromd/core/system.hpp"
#include "macromd/domain/domain.hpp"
#include "macromd/domain/periodic_halo.hpp"
#include "macromd/engine/simulation.hpp"
#include "macromd/force/lennard_jones.hpp"
#include "macromd/force/pair_force.hpp"
#include "macromd/io/thermo_log.hpp"

namespace macromd::testing {

// Particles placed uniformly at random in the box (std::mt19937_64, so reproducible), keeping
// at least `min_distance` between any two (including across periodic faces).
template <int D>
void add_random_particles(System<D>& system, int count, double min_distance, unsigned seed,
                          int n_species = 1) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::int64_t id = static_cast<std::int64_t>(system.particles.n_local()) + 1;
  int placed = 0, attempts = 0;
  while (placed < count && attempts < 1000000) {
    ++attempts;
    Vec<D> r;
    for (int d = 0; d < D; ++d)
      r[d] = system.box.lo[d] + unit(gen) * system.box.length(d) * (1.0 - 1e-12);
    bool ok = true;
    for (std::size_t j = 0; j < system.particles.n_local() && ok; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        double dx = r[d] - system.particles.x[d][j];
        if (system.box.periodic(d))
          dx -= system.box.length(d) * std::round(dx / system.box.length(d));
        r2 += dx * dx;
      }
      ok = r2 >= min_distance * min_distance;
    }
    if (!ok) continue;
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = unit(gen) - 0.5;
    system.particles.add(r, v, placed % n_species, id++);
    ++placed;
  }
}

// The phases of a neighbour-list rebuild as the engine runs them (domain, halo, list), for tests
// of the list or of a force term without an engine.
template <int D>
struct NeighborPhases {
  NeighborPhases(double cutoff, double skin) : domain(cutoff + skin), list(cutoff, skin) {}
  void rebuild(System<D>& s) {
    domain.update(s);
    halo.build(s.particles, s.box, list.cutoff() + list.skin());
    list.build(s);
  }
  // As the engine's step: a rebuild when the list is stale or a particle escaped, else the
  // ghosts follow their sources. Returns whether it rebuilt.
  bool update(System<D>& s) {
    if (list.stale(s) || domain.needs_update(s)) {
      rebuild(s);
      return true;
    }
    halo.update(s.particles);
    return false;
  }
  Domain<D> domain;
  PeriodicHalo<D> halo;
  NeighborList<D> list;
};

// One rebuild of `list` (its ghosts are not kept for later steps).
template <int D>
void rebuild(System<D>& s, NeighborList<D>& list) {
  Domain<D>(list.cutoff() + list.skin()).update(s);
  PeriodicHalo<D>().build(s.particles, s.box, list.cutoff() + list.skin());
  list.build(s);
}

template <int D>
ForceField<D> lj_forces(const System<D>& system) {
  ForceField<D> forces;
  forces.add(std::make_unique<PairForce<D, LennardJones>>(system.pairs));
  return forces;
}

// Total potential energy by the definition: every pair once, every periodic image within the
// cutoff (boxes here are at least two cutoffs wide, so one image per axis suffices).
template <int D>
double brute_force_energy(const System<D>& system) {
  const auto& p = system.particles;
  double energy = 0.0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    for (std::size_t j = i + 1; j < p.n_local(); ++j) {
      const PairParams& pp = system.pairs(p.species[i], p.species[j]);
      const auto prepared = LennardJones::prepare(pp);
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        double dx = p.x[d][i] - p.x[d][j];
        if (system.box.periodic(d))
          dx -= system.box.length(d) * std::round(dx / system.box.length(d));
        r2 += dx * dx;
      }
      if (r2 < prepared.rc2) energy += LennardJones::evaluate(r2, prepared).energy;
    }
  }
  return energy;
}

}  // namespace macromd::testing
