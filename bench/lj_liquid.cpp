// Times macromd on the reference Lennard-Jones liquid of shared/bench/in.lj2d and in.lj3d:
// same lattice, density, temperature, cutoff, skin and timestep, NVE. Prints one line,
//   macromd D=<d> N=<n> steps=<s> threads=<t> loop_seconds=<t> atom_steps_per_second=<r>
//   rebuilds=<k>
// which bench/compare_lammps parses. The loop excludes set-up, as LAMMPS's "Loop time" does.
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

#include "macromd/engine/simulation.hpp"
#include "macromd/force/make_pair_force.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/scene/liquid.hpp"

namespace {

template <int D>
int run(int cells, std::int64_t steps, double density, double temperature, int thermo_every) {
  using namespace macromd;
  LiquidSpec spec;
  spec.cells = cells;
  spec.density = density;
  spec.temperature = temperature;
  System<D> system = make_lattice_liquid<D>(spec);
  const std::size_t n = system.particles.n_local();
  ForceField<D> forces;
  forces.add(make_pair_force<D>(system.pairs));  // what a run builds: the LJ loop
  Simulation<D> sim(std::move(system), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<ThermoLog<D>>(thermo_every, "", nullptr));
  sim.setup();
  const auto start = std::chrono::steady_clock::now();
  sim.run(steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(
      "macromd D={} N={} steps={} threads={} loop_seconds={:.4f} atom_steps_per_second={:.4e} "
      "rebuilds={}\n",
      D, n, steps, omp_get_max_threads(), seconds, static_cast<double>(n) * steps / seconds,
      sim.neighbors().rebuilds());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    fmt::print(stderr, "usage: {} DIM CELLS STEPS [THERMO_EVERY]\n", argv[0]);
    return 2;
  }
  const int dim = std::atoi(argv[1]);
  const int cells = std::atoi(argv[2]);
  const std::int64_t steps = std::atoll(argv[3]);
  const int thermo = argc > 4 ? std::atoi(argv[4]) : 100;
  if (dim == 2) return run<2>(cells, steps, 0.8, 1.0, thermo);
  if (dim == 3) return run<3>(cells, steps, 0.8442, 1.44, thermo);
  fmt::print(stderr, "DIM must be 2 or 3\n");
  return 2;
}
