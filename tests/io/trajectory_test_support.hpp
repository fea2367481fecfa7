#pragma once
// Shared by the trajectory writer tests: small 2D and 3D systems, a recording observer that keeps
// what the system held at each written step (by id, straight from the particle columns, so that
// it does not share code with the writers), running a Simulation with writers, and running the
// third-party readers (Debian's python3-ase, python3-vtk9, python3-mdanalysis and lammps) whose
// line-based output ("keyword value value ...") is parsed here.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "macromd/core/system.hpp"
#include "macromd/engine/simulation.hpp"
#include "support/read_text.hpp"
#include "support/temp_dir.hpp"
#include "support/test_systems.hpp"

namespace macromd::trajectory_test {

namespace fs = std::filesystem;

// Each test's files live in their own temporary directory.
class TempDir : public testing::TempDir {
 public:
  TempDir() : testing::TempDir("macromd_traj") {}
};

using macromd::testing::read_text;

// ---- Systems ----

// 2D: x periodic, y reflecting, box not at the origin; species that are not chemical symbols
// (so extxyz falls back to "X"); two groups, one with a space in its name; hot enough that the
// neighbour list is rebuilt, and the particles re-sorted, during a few tens of steps.
[[nodiscard]] inline System<2> small_system_2d() {
  System<2> s;
  s.box = {{{-2.0, 1.0}}, {{8.0, 9.0}}, {Boundary::kPeriodic, Boundary::kReflecting}};
  s.pairs = PairTable({Species{"metal", 1.0, 1.0, 1.0}, Species{"wall", 3.0, 0.5, 1.2}}, 2.5);
  s.groups = {Group<2>{}, Group<2>{}};
  s.groups[1].name = "slab top";
  testing::add_random_particles(s, 40, 1.1, 7, 2);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i) {
    s.particles.group[i] = static_cast<int>(i % 3 == 0);
    for (int d = 0; d < 2; ++d) s.particles.v[d][i] *= 8.0;
  }
  return s;
}

// 3D: periodic x and y, reflecting z; species named by chemical symbols (extxyz keeps them).
[[nodiscard]] inline System<3> small_system_3d() {
  System<3> s;
  s.box = {{{0.0, -1.0, 0.5}},
           {{7.0, 6.5, 7.5}},
           {Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kReflecting}};
  s.pairs = PairTable({Species{"Ar", 1.0, 1.0, 1.0}, Species{"Cu", 2.5, 1.0, 1.0}}, 2.5);
  testing::add_random_particles(s, 50, 1.1, 11, 2);
  for (std::size_t i = 0; i < s.particles.n_local(); ++i)
    for (int d = 0; d < 3; ++d) s.particles.v[d][i] *= 8.0;
  return s;
}

// ---- What the system held at each written step ----

template <int D>
struct ParticleRecord {
  int species = 0;
  int group = 0;
  double mass = 0.0;
  std::array<double, D> x{}, v{}, f{};
  double pe = 0.0;
  std::array<double, kSymComponents<D>> virial{};
};

template <int D>
struct Snapshot {
  std::int64_t step = 0;
  double time = 0.0;
  std::vector<std::int64_t> storage_order;  // ids in index order, to see the re-sorts
  std::map<std::int64_t, ParticleRecord<D>> particles;
};

template <int D>
class Recorder final : public Observer<D> {
 public:
  Recorder(std::int64_t interval, std::vector<Snapshot<D>>* out)
      : Observer<D>(interval), out_(out) {}
  void observe(const System<D>& system, const StepInfo<D>& info) override {
    const auto& p = system.particles;
    Snapshot<D>& s = out_->emplace_back();
    s.step = system.step;
    s.time = system.time;
    for (std::size_t i = 0; i < p.n_local(); ++i) {
      s.storage_order.push_back(p.id[i]);
      ParticleRecord<D>& r = s.particles[p.id[i]];
      r.species = p.species[i];
      r.group = p.group[i];
      r.mass = system.pairs.mass(p.species[i]);
      for (int d = 0; d < D; ++d) {
        r.x[d] = p.x[d][i];
        r.v[d] = (*info.velocity)[d][i];
        r.f[d] = p.f[d][i];
      }
      r.pe = p.pe[i];
      for (int k = 0; k < kSymComponents<D>; ++k) r.virial[k] = p.virial[k][i];
    }
  }

 private:
  std::vector<Snapshot<D>>* out_;
};

template <int D>
struct RunResult {
  std::vector<Snapshot<D>> snapshots;
  std::int64_t rebuilds = 0;
  System<D> final_system;
};

// Runs `steps` steps with the writers and a recorder on the same interval, then finish().
template <int D>
[[nodiscard]] RunResult<D> run_with(System<D> system,
                                    std::vector<std::unique_ptr<Observer<D>>> writers,
                                    std::int64_t interval, std::int64_t steps) {
  RunResult<D> result;
  ForceField<D> forces = testing::lj_forces(system);
  Simulation<D> sim(std::move(system), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<Recorder<D>>(interval, &result.snapshots));
  for (auto& w : writers) sim.add_observer(std::move(w));
  sim.setup();
  sim.run(steps);
  sim.finish();
  result.rebuilds = sim.neighbors().rebuilds();
  result.final_system = sim.system();
  return result;
}

// The run the reader tests share: 40 steps, a frame every 10, with the particles re-sorted in
// between (checked: the storage order differs from id order and changes between frames).
template <int D>
void expect_resorted(const RunResult<D>& run) {
  ASSERT_EQ(run.snapshots.size(), 5u);
  EXPECT_GE(run.rebuilds, 2) << "the test run must re-sort the particles between frames";
  bool out_of_id_order = false, changed = false;
  for (std::size_t k = 0; k < run.snapshots.size(); ++k) {
    const auto& order = run.snapshots[k].storage_order;
    out_of_id_order = out_of_id_order || !std::is_sorted(order.begin(), order.end());
    if (k > 0) changed = changed || order != run.snapshots[k - 1].storage_order;
  }
  EXPECT_TRUE(out_of_id_order) << "storage order equals id order: sorting is not tested";
  EXPECT_TRUE(changed) << "storage order never changed between frames: re-sorts are not tested";
}

// ---- Third-party readers ----

struct Command {
  int status = -1;
  std::string output;  // stdout and stderr
};

[[nodiscard]] inline Command run_command(const std::string& command) {
  Command result;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, got);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Debian's Python modules are seen only by /usr/bin/python3 (docs: shared/DESIGN.md).
inline constexpr char kPython[] = "/usr/bin/python3";

// A missing module fails the test (never skips it), saying what to install.
[[nodiscard]] inline ::testing::AssertionResult python_module(const std::string& module,
                                                              const std::string& package) {
  const Command c = run_command(fmt::format("{} -W ignore -c 'import {}'", kPython, module));
  if (c.status == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << kPython << " cannot import " << module << " (" << c.output
                                       << "); install it with: apt-get install " << package;
}

[[nodiscard]] inline Command run_script(const std::string& script, const std::string& args) {
  return run_command(
      fmt::format("{} -W ignore '{}/{}' {}", kPython, MACROMD_TEST_DATA, script, args));
}

// One block of reader output: keyword -> values. "array <name>" style lines (a keyword followed
// by a name) are keyed "array:<name>" for the keywords in `named`.
using Block = std::map<std::string, std::vector<std::string>>;

// Splits reader output into a header block and one block per `frame` line.
struct ReaderOutput {
  Block header;
  std::vector<Block> frames;
};

[[nodiscard]] inline ReaderOutput parse_reader_output(const std::string& text,
                                                      const std::vector<std::string>& named) {
  ReaderOutput out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string key, word;
    if (!(words >> key)) continue;
    if (key == "frame") {
      out.frames.emplace_back();
      continue;
    }
    if (std::find(named.begin(), named.end(), key) != named.end() && words >> word)
      key += ":" + word;
    Block& block = out.frames.empty() ? out.header : out.frames.back();
    std::vector<std::string>& values = block[key];
    while (words >> word) values.push_back(word);
  }
  return out;
}

[[nodiscard]] inline std::vector<double> doubles(const std::vector<std::string>& words) {
  std::vector<double> out;
  for (const std::string& w : words) out.push_back(std::stod(w));
  return out;
}

[[nodiscard]] inline std::vector<std::int64_t> integers(const std::vector<std::string>& words) {
  std::vector<std::int64_t> out;
  for (const std::string& w : words) out.push_back(std::stoll(w));
  return out;
}

// Values of `key`, or a failure naming what the reader printed.
[[nodiscard]] inline const std::vector<std::string>& values(const Block& block,
                                                            const std::string& key) {
  static const std::vector<std::string> kNone;
  const auto it = block.find(key);
  if (it == block.end()) {
    ADD_FAILURE() << "the reader printed no '" << key << "'";
    return kNone;
  }
  return it->second;
}

// |a - b| <= tolerance * max(1, |b|) element by element.
inline void expect_near_all(const std::vector<double>& actual, const std::vector<double>& expected,
                            double tolerance, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t k = 0; k < actual.size(); ++k)
    EXPECT_LE(std::abs(actual[k] - expected[k]), tolerance * std::max(1.0, std::abs(expected[k])))
        << what << "[" << k << "]: " << actual[k] << " vs " << expected[k];
}

// Per-particle values of a snapshot in id order, padded to three components.
template <int D>
[[nodiscard]] std::vector<double> by_id(const Snapshot<D>& s,
                                        NoDeduce<std::array<double, D> ParticleRecord<D>::*> field,
                                        int width = 3) {
  std::vector<double> out;
  for (const auto& [id, r] : s.particles)
    for (int d = 0; d < width; ++d) out.push_back(d < D ? (r.*field)[d] : 0.0);
  return out;
}

template <int D>
[[nodiscard]] std::vector<std::int64_t> ids(const Snapshot<D>& s) {
  std::vector<std::int64_t> out;
  for (const auto& [id, r] : s.particles) out.push_back(id);
  return out;
}

}  // namespace macromd::trajectory_test
