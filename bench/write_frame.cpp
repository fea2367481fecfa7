// Writing speed of one trajectory frame in each format: 1e6 particles in a 2D box of number
// density 0.8 at random positions (ids shuffled against storage order, as after a neighbour
// rebuild), columns id species position velocity (the default). Each format is timed from
// observe() to finish() - gathering and sorting by id, formatting, writing, renaming - three
// times; the median is printed with the file size and MB/s (10^6 bytes per second of wall time).
//
//   ./build/release/bench/bench_write_frame [particles] [--dir /tmp/macromd_bench_write]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/io/trajectory_factory.hpp"

namespace {

namespace fs = std::filesystem;
using macromd::Observer;
using macromd::OutputSpec;
using macromd::StepInfo;
using macromd::System;

System<2> random_system(std::size_t n, std::array<std::vector<double>, 2>& velocity) {
  System<2> s;
  const double side = std::sqrt(static_cast<double>(n) / 0.8);
  s.box = {
      {{0.0, 0.0}}, {{side, side}}, {macromd::Boundary::kPeriodic, macromd::Boundary::kReflecting}};
  s.pairs = macromd::PairTable(
      {macromd::Species{"a", 1.0, 1.0, 1.0}, macromd::Species{"b", 2.0, 1.0, 1.0}}, 2.5);
  s.groups = {macromd::Group<2>{}};
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::int64_t> ids(n);
  std::iota(ids.begin(), ids.end(), 1);
  std::shuffle(ids.begin(), ids.end(), gen);
  for (std::size_t i = 0; i < n; ++i)
    s.particles.add({{unit(gen) * side, unit(gen) * side}}, {{gauss(gen), gauss(gen)}},
                    static_cast<int>(i % 2), ids[i]);
  for (int d = 0; d < 2; ++d)
    velocity[d].assign(s.particles.v[d].begin(), s.particles.v[d].begin() + n);
  s.step = 1000;
  s.time = 5.0;
  return s;
}

[[nodiscard]] std::uintmax_t bytes_under(const fs::path& dir) {
  std::uintmax_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) total += e.file_size();
  return total;
}

struct Timing {
  double wall = 0.0, cpu = 0.0;
  std::uintmax_t bytes = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1'000'000;
  fs::path root = fs::temp_directory_path() / "macromd_bench_write";
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--dir" && k + 1 < argc)
      root = argv[++k];
    else
      n = static_cast<std::size_t>(std::atof(arg.c_str()));
  }
  std::array<std::vector<double>, 2> velocity;
  const System<2> system = random_system(n, velocity);
  StepInfo<2> info;
  info.dt = 0.005;
  info.velocity = &velocity;

  struct Case {
    std::string label, format;
    std::map<std::string, std::string> options;
  };
  const Case cases[] = {
      {"extxyz", "extxyz", {}},
      {"lammps-dump", "lammps-dump", {}},
      {"vtu", "vtu", {}},
      {"h5md", "h5md", {}},
      {"h5md compression=1", "h5md", {{"compression", "1"}}},
      {"h5md compression=6", "h5md", {{"compression", "6"}}},
      {"lammps-data", "lammps-data", {}},
  };
  fmt::print("{} particles, 2D, columns id species position velocity; median of 3\n", n);
  fmt::print("{:<20} {:>10} {:>9} {:>9} {:>9}\n", "format", "MB", "wall s", "cpu s", "MB/s");
  for (const Case& c : cases) {
    std::vector<Timing> runs;
    for (int repeat = 0; repeat < 3; ++repeat) {
      const fs::path dir = root / fmt::format("run{}", repeat);
      fs::remove_all(dir);
      fs::create_directories(dir);
      OutputSpec spec;
      spec.format = c.format;
      spec.every = 1000;
      spec.columns = {"id", "species", "position", "velocity"};
      spec.options = c.options;
      const auto wall0 = std::chrono::steady_clock::now();
      const std::clock_t cpu0 = std::clock();
      {
        std::unique_ptr<Observer<2>> writer =
            macromd::make_trajectory_writer<2>(spec, dir.string());
        writer->observe(system, info);
        writer->finish(system);
      }
      Timing t;
      t.cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      t.bytes = bytes_under(dir);
      runs.push_back(t);
      fs::remove_all(dir);
    }
    std::sort(runs.begin(), runs.end(),
              [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
    const Timing& median = runs[1];
    std::vector<double> cpus = {runs[0].cpu, runs[1].cpu, runs[2].cpu};
    std::sort(cpus.begin(), cpus.end());
    const double mb = static_cast<double>(median.bytes) / 1e6;
    fmt::print("{:<20} {:>10.1f} {:>9.3f} {:>9.3f} {:>9.1f}\n", c.label, mb, median.wall, cpus[1],
               mb / median.wall);
  }
  fs::remove_all(root);
  return 0;
}
