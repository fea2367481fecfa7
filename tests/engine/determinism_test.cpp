// Bitwise determinism: the same run on 1 and 2 OpenMP threads gives byte-identical thermo.csv
// and a bit-identical final state (positions and velocities, matched by particle id).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "macromd/scene/liquid.hpp"
#include "support/test_systems.hpp"

namespace macromd {
namespace {

struct Outcome {
  std::string thermo_csv;
  std::map<std::int64_t, std::vector<double>> state;  // id -> x, v
};

template <int D>
Outcome run_with_threads(System<D> system, int threads, const std::string& tag) {
  omp_set_num_threads(threads);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("macromd_determinism_" + tag + "_" + std::to_string(threads));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "thermo.csv").string();
  ForceField<D> forces = testing::lj_forces(system);
  Simulation<D> sim(std::move(system), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<ThermoLog<D>>(10, csv, nullptr));
  sim.setup();
  sim.run(600);
  sim.finish();
  Outcome out;
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  out.thermo_csv = text.str();
  const auto& p = sim.system().particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    auto& row = out.state[p.id[i]];
    for (int d = 0; d < D; ++d) row.push_back(p.x[d][i]);
    for (int d = 0; d < D; ++d) row.push_back(p.v[d][i]);
  }
  std::filesystem::remove_all(dir);
  return out;
}

template <int D>
void expect_identical(const System<D>& system, const std::string& tag) {
  const Outcome one = run_with_threads(system, 1, tag);
  const Outcome two = run_with_threads(system, 2, tag);
  omp_set_num_threads(1);
  ASSERT_GT(one.thermo_csv.size(), 1000u);
  EXPECT_EQ(one.thermo_csv, two.thermo_csv);
  ASSERT_EQ(one.state.size(), two.state.size());
  for (const auto& [id, row] : one.state) {
    const auto& other = two.state.at(id);
    EXPECT_EQ(std::memcmp(row.data(), other.data(), row.size() * sizeof(double)), 0)
        << "particle " << id;
  }
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalLiquidRun2D) {
  LiquidSpec spec;
  spec.cells = 30;
  expect_identical(make_lattice_liquid<2>(spec), "liquid2d");
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalMixtureWithWallsAndOpenFaces3D) {
  System<3> s;
  s.box = {
      {{0, 0, 0}}, {{12, 12, 12}}, {Boundary::kPeriodic, Boundary::kReflecting, Boundary::kOpen}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 3.0, 0.5, 1.2}}, 2.5);
  testing::add_random_particles(s, 900, 1.0, 42, 2);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    for (int d = 0; d < 3; ++d) s.particles.v[d][i] *= 6.0;  // hot enough to leave
  expect_identical(s, "mixture3d");
}

}  // namespace
}  // namespace macromd
