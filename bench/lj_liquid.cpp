// Times macromd on the reference Lennard-Jones liquid of shared/bench/in.lj2d and in.lj3d:
// same lattice, density, temperature, cutoff, skin and timestep, NVE. Prints one line,
//   macromd D=<d> N=<n> steps=<s> threads=<t> loop_seconds=<t> atom_steps_per_second=<r>
//   rebuilds=<k>
// which bench/compare_lammps parses, then the seconds of each phase of the step over the set-up
// and the run (engine/phase_timers.hpp) and each one's share of their sum:
//   phases integrate=<s> ... neighbor=<s> force=<s> observers=<s>
//   shares integrate=<%> ... neighbor=<%> force=<%> observers=<%> rebuild=<%>
// (rebuild: domain + halo + neighbor, everything a neighbour-list rebuild costs). The loop excludes
// set-up, as LAMMPS's "Loop time" does.
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>

#include "lj_workload.hpp"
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
  const PhaseTimers& t = sim.timings();
  std::string phases = "phases", shares = "shares";
  for (int k = 0; k < kPhaseCount; ++k) {
    const double s = t.seconds(static_cast<Phase>(k));
    phases += fmt::format(" {}={:.4f}", kPhaseName[k], s);
    shares += fmt::format(" {}={:.1f}", kPhaseName[k], 100.0 * s / t.total());
  }
  const double rebuild =
      t.seconds(Phase::kDomain) + t.seconds(Phase::kHalo) + t.seconds(Phase::kNeighbor);
  fmt::print("{}\n{} rebuild={:.1f}\n", phases, shares, 100.0 * rebuild / t.total());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return macromd::bench::run_lj_workload(argc, argv, &run<2>, &run<3>);
}
