// Where the bytes of a run go: the reference Lennard-Jones liquid of bench/lj_liquid.cpp (the
// workload of bench/compare_lammps), run for STEPS steps, then
//   - the bytes each owner in the engine holds (capacities: Simulation::memory_held), per
//     particle;
//   - the process's resident memory (VmRSS) at start, after building the system, after the set-up
//     (first neighbour build and forces) and after the run, and its peak (VmHWM), per particle
//     of the run above the resident memory at start (the program and its libraries).
// The peak exceeds the sum of the owners by what lives only inside a step: the sort's temporary
// columns, the cell grid of a rebuild, the threads' candidate buffers.
//
//   bench_memory DIM CELLS STEPS [THERMO_EVERY]     (e.g. 2 708 100: 1002528 atoms)
#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "lj_workload.hpp"
#include "macromd/engine/simulation.hpp"
#include "macromd/force/make_pair_force.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/scene/liquid.hpp"

namespace {

// A "Vm...:" line of /proc/self/status, in bytes.
double status_bytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string name;
  double kb = 0.0;
  std::string unit;
  while (in >> name) {
    if (name == key + ":") {
      in >> kb;
      return kb * 1024.0;
    }
    std::getline(in, unit);
  }
  return 0.0;
}

template <int D>
int run(int cells, std::int64_t steps, double density, double temperature, int thermo_every) {
  using namespace macromd;
  const double at_start = status_bytes("VmRSS");
  LiquidSpec spec;
  spec.cells = cells;
  spec.density = density;
  spec.temperature = temperature;
  System<D> system = make_lattice_liquid<D>(spec);
  const double n = static_cast<double>(system.particles.n_local());
  const double built = status_bytes("VmRSS");
  ForceField<D> forces;
  forces.add(make_pair_force<D>(system.pairs));
  Simulation<D> sim(std::move(system), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<ThermoLog<D>>(thermo_every, "", nullptr));
  sim.setup();
  const double set_up = status_bytes("VmRSS");
  const double set_up_peak = status_bytes("VmHWM");
  sim.run(steps);
  const double after = status_bytes("VmRSS");
  const double peak = status_bytes("VmHWM");

  fmt::print("D={} N={} steps={} rebuilds={} ghosts={} longest_row={} mean_row={:.2f}\n", D,
             static_cast<std::size_t>(n), steps, sim.neighbors().rebuilds(),
             sim.system().particles.n_ghost(), sim.neighbors().longest_row(),
             sim.neighbors().total_pairs() / n);
  fmt::print("{:<36} {:>12} {:>10}\n", "held by", "MB", "B/particle");
  double sum = 0.0;
  for (const auto& share : sim.memory_held()) {
    sum += static_cast<double>(share.bytes);
    fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", share.what, share.bytes / 1e6, share.bytes / n);
  }
  fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", "sum of the above", sum / 1e6, sum / n);
  fmt::print("{:<36} {:>12.2f}\n", "RSS at start (program, libraries)", at_start / 1e6);
  fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", "RSS after building the system", built / 1e6,
             (built - at_start) / n);
  fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", "RSS after set-up", set_up / 1e6,
             (set_up - at_start) / n);
  fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", "peak RSS by the end of set-up", set_up_peak / 1e6,
             (set_up_peak - at_start) / n);
  fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", "RSS after the run", after / 1e6,
             (after - at_start) / n);
  fmt::print("{:<36} {:>12.2f} {:>10.1f}\n", "peak RSS (VmHWM)", peak / 1e6, (peak - at_start) / n);
  fmt::print("peak_bytes_per_particle={:.1f} peak_bytes_per_particle_with_program={:.1f}\n",
             (peak - at_start) / n, peak / n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return macromd::bench::run_lj_workload(argc, argv, &run<2>, &run<3>);
}
