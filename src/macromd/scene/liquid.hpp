#pragma once
// A periodic box filled with one species on a lattice at a given density and temperature: the
// reference Lennard-Jones liquid of the benchmarks (shared/bench/in.lj2d, in.lj3d) and of the
// conservation tests, built exactly as the LAMMPS inputs build it (`lattice`, `region box
// block 0 n 0 n [0 n]`, `create_atoms`).
#include <cstdint>

#include "macromd/core/system.hpp"
#include "macromd/scene/lattice.hpp"

namespace macromd {

struct LiquidSpec {
  int cells = 10;  // unit cells per axis
  double density = 0.8;
  double temperature = 1.0;
  double cutoff = 2.5;
  std::uint64_t seed = 87287;
};

template <int D>
[[nodiscard]] System<D> make_lattice_liquid(const LiquidSpec& spec);

}  // namespace macromd
