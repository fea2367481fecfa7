#pragma once
// The command line of the benchmarks that run the reference Lennard-Jones liquid of
// shared/bench/in.lj2d and in.lj3d (bench_lj_liquid, bench_memory): DIM CELLS STEPS
// [THERMO_EVERY], and the density and temperature of that workload, which bench/compare_lammps's
// LAMMPS inputs use too. One place, so that the benchmarks cannot drift apart.
#include <fmt/format.h>

#include <cstdint>
#include <cstdlib>

namespace macromd::bench {

// run(cells, steps, density, temperature, thermo_every) of one dimension.
using LjRun = int (*)(int, std::int64_t, double, double, int);

// Calls run2 or run3 as the arguments ask and returns its status; 2 with a usage line for
// arguments it cannot read.
inline int run_lj_workload(int argc, char** argv, LjRun run2, LjRun run3) {
  if (argc < 4) {
    fmt::print(stderr, "usage: {} DIM CELLS STEPS [THERMO_EVERY]\n", argv[0]);
    return 2;
  }
  const int dim = std::atoi(argv[1]);
  const int cells = std::atoi(argv[2]);
  const std::int64_t steps = std::atoll(argv[3]);
  const int thermo = argc > 4 ? std::atoi(argv[4]) : 100;
  if (dim == 2) return run2(cells, steps, 0.8, 1.0, thermo);
  if (dim == 3) return run3(cells, steps, 0.8442, 1.44, thermo);
  fmt::print(stderr, "DIM must be 2 or 3\n");
  return 2;
}

}  // namespace macromd::bench
