// Cross-checks of the engine against LAMMPS (`lmp`, 29 Sep 2021, Debian package `lammps`) on
// identical configurations: the same positions, species, masses and bit-identical whole-step
// velocities v(0) go to both programs (LAMMPS through a data file written with %.17g), both run
// 100 steps of NVE, and the per-particle potential energy, the pressure and the kinetic energy are
// compared at every step, the positions at the end.
//
// Why the two should agree to round-off:
//   - macromd's leap-frog, started from v(-1/2) = v(0) - F(0) dt / 2m, visits the same positions
//     as LAMMPS's velocity Verlet (`fix nve`), and its whole-step velocity
//     v(n) = v(n-1/2) + F(n) dt / 2m is the one velocity Verlet reports;
//   - LJ 12/6 truncated at rc and shifted to E(rc) = 0 is `pair_style lj/cut` with
//     `pair_modify shift yes`, with every pair's epsilon, sigma and cutoff given explicitly;
//   - energies are per particle (`thermo_modify norm yes`, the lj-units default);
//   - P = (2 K_th + W) / (D V) is LAMMPS's `compute pressure` with K_th the kinetic energy
//     seen from the centre of mass (see kCentreOfMass below for when that matters);
//   - a reflecting face mirrors x -> 2 lo - x, v_n -> -v_n after the drift, as
//     `fix wall/reflect ... EDGE` does in post_integrate.
// What differs is only the order of floating-point sums (full list here, half list with
// Newton's third law there) and a few roundings in the kicks: about 1e-16 relative per step,
// grown by the chaos of the dynamics over 100 steps (0.5 tau) to well below the tolerances.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp (POSIX)

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "macromd/core/box.hpp"
#include "macromd/core/species.hpp"
#include "macromd/core/system.hpp"
#include "macromd/engine/simulation.hpp"
#include "macromd/force/make_pair_force.hpp"
#include "macromd/force/potentials.hpp"
#include "macromd/io/lammps_data.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/scene/lattice.hpp"
#include "macromd/scene/velocities.hpp"
#include "support/read_text.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kSteps = 100;

// Relative tolerance of the per-step energies and pressure.
constexpr double kRelativeTolerance = 1e-9;
// Absolute tolerance of the final positions, in sigma.
constexpr double kPositionTolerance = 1e-7;

// Global observables of one whole step, as both programs report them.
struct Row {
  std::int64_t step = 0;
  double pe = 0.0;        // potential energy per particle
  double pressure = 0.0;  // see PressureFrom
  double ke = 0.0;        // kinetic energy per particle (all of it, not relative to the COM)
};

struct Trajectory {
  std::vector<Row> rows;                                    // steps 0..kSteps
  std::map<std::int64_t, std::array<double, 3>> positions;  // final, by particle id
  std::int64_t lost = 0;                                    // macromd only: open faces
};

// LAMMPS's thermo `press` takes the kinetic part from `thermo_temp`, which does not subtract
// the centre-of-mass velocity; macromd's pressure does. With periodic boundaries the total
// momentum is zero to round-off (assign_temperature removes it, pair forces conserve it), so
// both agree. A reflecting wall changes the momentum at every bounce, and then only a pressure
// built on `compute temp/com` is the same quantity as macromd's.
enum class PressureFrom { kThermoPress, kCentreOfMass };

// ---------------------------------------------------------------------------------------------
// Building the configurations.

// A 64-bit mixer (splitmix64's finaliser): a reproducible, well-spread species pattern.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// `cells` unit cells of `lattice` per axis, all of species 0, at rest. On a periodic axis the box
// is exactly `cells` cells long. On a reflecting axis the layers of lattice points (spaced half
// a cell apart in every lattice used here) are centred with a gap of `wall_gap` to each face.
template <int D>
System<D> lattice_system(const Lattice<D>& lattice, int cells,
                         const std::array<Boundary, D>& boundary, double wall_gap,
                         PairTable pairs) {
  System<D> system;
  system.pairs = std::move(pairs);
  const Vec<D> cell = lattice.cell();
  Vec<D> origin{};
  for (int d = 0; d < D; ++d) {
    system.box.boundary[d] = boundary[d];
    system.box.lo[d] = 0.0;
    if (boundary[d] == Boundary::kPeriodic) {
      system.box.hi[d] = cells * cell[d];
    } else {
      system.box.hi[d] = (cells - 0.5) * cell[d] + 2.0 * wall_gap;
      origin[d] = wall_gap;
    }
  }
  std::int64_t id = 1;
  for (const Vec<D>& r : lattice.points(system.box.lo, system.box.hi, origin))
    system.particles.add(r, Vec<D>{}, 0, id++);
  return system;
}

// ---------------------------------------------------------------------------------------------
// Running macromd.

template <int D>
Trajectory run_macromd(System<D> system, const EngineSettings& settings, std::int64_t steps) {
  ForceField<D> forces;
  forces.add(make_pair_force<D>(system.pairs));
  Simulation<D> sim(std::move(system), std::move(forces), settings);
  auto log = std::make_unique<ThermoLog<D>>(1, "", nullptr);
  const ThermoLog<D>* thermo = log.get();
  sim.add_observer(std::move(log));
  sim.setup();
  sim.run(steps);
  sim.finish();

  Trajectory out;
  for (const Thermo<D>& t : thermo->history())
    out.rows.push_back({t.step, t.potential_energy, t.pressure, t.kinetic_energy});
  const auto& p = sim.system().particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    std::array<double, 3> r{};
    for (int d = 0; d < D; ++d) r[d] = p.x[d][i];
    out.positions[p.id[i]] = r;
  }
  out.lost = sim.system().lost;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Running LAMMPS.

struct LammpsResult {
  Trajectory run;
  std::string error;  // empty on success
};

constexpr const char* kInstallHint = "install the Debian package lammps (apt-get install lammps)";

template <int D>
LammpsData to_lammps_data(const System<D>& system) {
  LammpsData data;
  data.title = "macromd LAMMPS cross-check";
  for (int d = 0; d < 3; ++d) {
    // A 2D system lives in the plane z = 0 of a thin periodic slab, as LAMMPS wants it.
    data.lo[d] = d < D ? system.box.lo[d] : -0.5;
    data.hi[d] = d < D ? system.box.hi[d] : 0.5;
  }
  data.n_types = system.pairs.size();
  for (int s = 0; s < system.pairs.size(); ++s) data.masses.push_back(system.pairs.mass(s));
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    LammpsAtom atom{p.id[i], p.species[i] + 1, {}, {}};
    std::array<double, 3> v{};
    for (int d = 0; d < D; ++d) {
      atom.x[d] = p.x[d][i];
      v[d] = p.v[d][i];  // before setup() these are the whole-step v(0)
    }
    data.atoms.push_back(atom);
    data.velocities.push_back(v);
  }
  return data;
}

template <int D>
std::string lammps_input(const System<D>& system, const EngineSettings& settings,
                         std::int64_t steps) {
  std::string boundary, walls;
  for (int d = 0; d < 3; ++d) {
    const Boundary b = d < D ? system.box.boundary[d] : Boundary::kPeriodic;
    boundary += b == Boundary::kPeriodic ? " p" : " f";
    if (b == Boundary::kReflecting) walls += fmt::format(" {0}lo EDGE {0}hi EDGE", kAxisName[d]);
  }
  const PairTable& pairs = system.pairs;
  // Each pair in its LAMMPS style (force/potentials.hpp): lj/cut alone, or a hybrid of
  // lj/cut, mie/cut, morse and zero.
  std::string coeffs;
  std::vector<std::string> styles;
  for (int a = 0; a < pairs.size(); ++a)
    for (int b = a; b < pairs.size(); ++b) {
      const std::string style = lammps_style(pairs(a, b));
      if (std::find(styles.begin(), styles.end(), style) == styles.end()) styles.push_back(style);
      std::string coeff = lammps_pair_coeff(pairs(a, b));
      if (styles.size() == 1 && style == "lj/cut") coeff = coeff.substr(style.size() + 1);
      coeffs += fmt::format("pair_coeff {} {} {}\n", a + 1, b + 1, coeff);
    }
  std::string style = fmt::format("lj/cut {:.17g}", pairs.max_cutoff());
  if (styles.size() > 1 || styles[0] != "lj/cut") {
    style = "hybrid";
    for (const std::string& s : styles) style += fmt::format(" {} {:.17g}", s, pairs.max_cutoff());
    coeffs.clear();
    for (int a = 0; a < pairs.size(); ++a)
      for (int b = a; b < pairs.size(); ++b)
        coeffs +=
            fmt::format("pair_coeff {} {} {}\n", a + 1, b + 1, lammps_pair_coeff(pairs(a, b)));
  }

  std::string in;
  in += fmt::format("units lj\ndimension {}\nboundary{}\natom_style atomic\n", D, boundary);
  in += "read_data system.data\n";
  in += fmt::format("pair_style {}\n{}pair_modify shift yes\n", style, coeffs);
  // Rebuild whenever any atom has moved skin/2, as macromd does (only summation order depends
  // on when lists are rebuilt, never which pairs interact).
  in +=
      fmt::format("neighbor {:.17g} bin\nneigh_modify delay 0 every 1 check yes\n", settings.skin);
  in += "compute tcom all temp/com\ncompute pcom all pressure tcom\n";
  in += "fix 1 all nve\n";
  if (D == 2) in += "fix 2 all enforce2d\n";
  if (!walls.empty()) in += fmt::format("fix 3 all wall/reflect{}\n", walls);
  in += fmt::format("timestep {:.17g}\n", settings.dt);
  in += "thermo 1\nthermo_style custom step pe press ke c_pcom\n";
  in += "thermo_modify format float %.17g\n";
  in += fmt::format("run {}\n", steps);
  in += "write_dump all custom final.dump id x y z modify sort id format float %.17g\n";
  return in;
}

using testing::read_text;

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool parse_double(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

// Lines of the log that say what went wrong, for the failure message.
std::string error_lines(const std::string& log) {
  std::istringstream in(log);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.find("ERROR") != std::string::npos) out += line + "\n";
  return out;
}

// Thermo rows of the (single) run in a LAMMPS log: after the "Step ..." header, until "Loop".
std::string parse_thermo(const std::string& log, PressureFrom pressure, std::vector<Row>& rows) {
  std::istringstream in(log);
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    const auto t = split(line);
    if (t.empty()) continue;
    if (!in_table) {
      if (t[0] == "Step") {
        if (t.size() != 5) return "unexpected thermo header: " + line;
        in_table = true;
      }
      continue;
    }
    if (t[0] == "Loop") return {};
    if (t.size() != 5) continue;  // a WARNING line in the table
    Row r;
    double step = 0.0, v[4];
    bool ok = parse_double(t[0], step) && step == std::floor(step);
    for (int k = 0; k < 4; ++k) ok = ok && parse_double(t[k + 1], v[k]);
    if (!ok) continue;
    r.step = static_cast<std::int64_t>(step);
    r.pe = v[0];
    r.pressure = pressure == PressureFrom::kThermoPress ? v[1] : v[3];
    r.ke = v[2];
    rows.push_back(r);
  }
  return in_table ? "the thermo table has no end (no 'Loop time' line)" : "no thermo table";
}

std::string parse_dump(const std::string& dump,
                       std::map<std::int64_t, std::array<double, 3>>& positions) {
  std::istringstream in(dump);
  std::string line;
  std::int64_t n = -1;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0 && std::getline(in, line)) n = std::stoll(line);
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      if (line != "ITEM: ATOMS id x y z") return "unexpected dump columns: " + line;
      for (std::int64_t k = 0; k < n && std::getline(in, line); ++k) {
        const auto t = split(line);
        std::array<double, 3> r{};
        if (t.size() != 4 || !parse_double(t[1], r[0]) || !parse_double(t[2], r[1]) ||
            !parse_double(t[3], r[2]))
          return "bad dump line: " + line;
        positions[std::stoll(t[0])] = r;
      }
      return static_cast<std::int64_t>(positions.size()) == n ? "" : "dump is short";
    }
  }
  return "no ITEM: ATOMS in the dump";
}

// Runs `steps` steps of NVE of `system` (positions, species, masses, pair table and whole-step
// velocities as given) in LAMMPS, in a fresh directory under the system temporary directory
// that is removed afterwards, unless the run fails (the message then names it).
template <int D>
LammpsResult run_lammps(const System<D>& system, const EngineSettings& settings, std::int64_t steps,
                        PressureFrom pressure) {
  LammpsResult result;
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) {
    result.error = fmt::format("the LAMMPS binary `lmp` is not on PATH: {}", kInstallHint);
    return result;
  }
  std::string pattern = (fs::temp_directory_path() / "macromd_lammps_crosscheck_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    result.error = "cannot create a temporary directory " + pattern;
    return result;
  }
  const fs::path dir = pattern;
  try {
    write_lammps_data((dir / "system.data").string(), to_lammps_data(system));
  } catch (const std::exception& e) {
    result.error =
        fmt::format("cannot write the LAMMPS data file in {}: {}", dir.string(), e.what());
    return result;
  }
  std::ofstream(dir / "in.test") << lammps_input(system, settings, steps);

  const std::string command = fmt::format(
      "cd '{}' && lmp -in in.test -log log.lammps -screen none > lmp.out 2>&1", dir.string());
  const int status = std::system(command.c_str());
  const std::string log = read_text(dir / "log.lammps");
  if (status != 0) {
    result.error = fmt::format("`{}` failed (status {}); if lmp cannot run at all, {}.\n{}{}See {}",
                               command, status, kInstallHint, error_lines(log),
                               read_text(dir / "lmp.out"), dir.string());
    return result;
  }
  std::string problem = parse_thermo(log, pressure, result.run.rows);
  if (problem.empty() && static_cast<std::int64_t>(result.run.rows.size()) != steps + 1)
    problem = fmt::format("{} thermo rows, expected {}", result.run.rows.size(), steps + 1);
  // A dangerous build means LAMMPS itself may have missed a pair: its numbers would be no
  // reference.
  if (problem.empty() && log.find("Dangerous builds = 0") == std::string::npos)
    problem = "LAMMPS reports dangerous neighbour list builds";
  if (problem.empty()) problem = parse_dump(read_text(dir / "final.dump"), result.run.positions);
  if (!problem.empty()) {
    result.error = fmt::format("LAMMPS output in {}: {}", dir.string(), problem);
    return result;
  }
  fs::remove_all(dir);
  return result;
}

// ---------------------------------------------------------------------------------------------
// Comparing.

// Largest differences seen over a run.
struct Agreement {
  double pe = 0.0;        // relative
  double pressure = 0.0;  // relative, with the floor below
  double ke = 0.0;        // relative
  double position = 0.0;  // absolute, sigma
};

double relative(double a, double b, double floor) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor, 1e-300});
}

// Compares step by step and at the end; reports each kind of disagreement for its first step
// only, so that a wrong run prints a few lines, not hundreds.
template <int D>
Agreement expect_agreement(const Trajectory& engine, const Trajectory& lammps, const Box<D>& box,
                           std::size_t n_particles) {
  Agreement worst;
  EXPECT_EQ(engine.rows.size(), lammps.rows.size());
  // P = P_kin + P_vir with P_kin = 2 K / (D V) > 0. Round-off in each is relative to that term,
  // so where the virial cancels the kinetic term the relative error of their sum grows without
  // bound although both programs are right. The floor is the size of the terms over the run:
  // the largest of |P| and P_kin.
  double pressure_scale = 0.0;
  for (const Row& r : lammps.rows)
    pressure_scale = std::max({pressure_scale, std::abs(r.pressure),
                               2.0 * r.ke * static_cast<double>(n_particles) / (D * box.volume())});
  bool pe_reported = false, pressure_reported = false, ke_reported = false;
  const std::size_t rows = std::min(engine.rows.size(), lammps.rows.size());
  for (std::size_t k = 0; k < rows; ++k) {
    const Row& a = engine.rows[k];
    const Row& b = lammps.rows[k];
    if (a.step != b.step) {
      ADD_FAILURE() << "row " << k << " is step " << a.step << " in macromd, " << b.step
                    << " in LAMMPS";
      break;
    }
    const double pe = relative(a.pe, b.pe, 0.0);
    const double pressure = relative(a.pressure, b.pressure, pressure_scale);
    const double ke = relative(a.ke, b.ke, 0.0);
    worst.pe = std::max(worst.pe, pe);
    worst.pressure = std::max(worst.pressure, pressure);
    worst.ke = std::max(worst.ke, ke);
    if (pe > kRelativeTolerance && !std::exchange(pe_reported, true))
      ADD_FAILURE() << fmt::format(
          "potential energy per particle at step {}: macromd {:.17g}, "
          "LAMMPS {:.17g}, relative difference {:.3g}",
          a.step, a.pe, b.pe, pe);
    if (pressure > kRelativeTolerance && !std::exchange(pressure_reported, true))
      ADD_FAILURE() << fmt::format(
          "pressure at step {}: macromd {:.17g}, LAMMPS {:.17g}, "
          "relative difference {:.3g} (floor {:.3g})",
          a.step, a.pressure, b.pressure, pressure, pressure_scale);
    if (ke > kRelativeTolerance && !std::exchange(ke_reported, true))
      ADD_FAILURE() << fmt::format(
          "kinetic energy per particle at step {}: macromd {:.17g}, "
          "LAMMPS {:.17g}, relative difference {:.3g}",
          a.step, a.ke, b.ke, ke);
  }

  EXPECT_EQ(engine.positions.size(), n_particles);
  EXPECT_EQ(lammps.positions.size(), n_particles);
  std::size_t position_failures = 0;
  for (const auto& [id, r] : engine.positions) {
    const auto it = lammps.positions.find(id);
    if (it == lammps.positions.end()) {
      ADD_FAILURE() << "particle " << id << " is missing from the LAMMPS dump";
      continue;
    }
    for (int d = 0; d < D; ++d) {
      // Both programs wrap periodic coordinates, but only when they rebuild their lists.
      double delta = r[d] - it->second[d];
      if (box.periodic(d)) delta -= box.length(d) * std::round(delta / box.length(d));
      worst.position = std::max(worst.position, std::abs(delta));
      if (std::abs(delta) > kPositionTolerance && position_failures++ < 3)
        ADD_FAILURE() << fmt::format("final {} of particle {}: macromd {:.17g}, LAMMPS {:.17g}",
                                     kAxisName[d], id, r[d], it->second[d]);
    }
  }
  EXPECT_EQ(position_failures, 0u)
      << "final positions differing by more than " << kPositionTolerance;
  std::printf(
      "[ compared ] %zu particles, %zu steps: largest relative difference pe %.3g, pressure %.3g, "
      "ke %.3g; largest |dx| %.3g sigma\n",
      n_particles, rows, worst.pe, worst.pressure, worst.ke, worst.position);
  return worst;
}

// Runs both programs on `system` and checks that they agree.
template <int D>
void expect_same_run(const System<D>& system, const EngineSettings& settings,
                     PressureFrom pressure) {
  const auto start = std::chrono::steady_clock::now();
  const LammpsResult reference = run_lammps(system, settings, kSteps, pressure);
  ASSERT_TRUE(reference.error.empty()) << reference.error;
  const auto middle = std::chrono::steady_clock::now();
  const Trajectory engine = run_macromd(system, settings, kSteps);
  const auto end = std::chrono::steady_clock::now();
  EXPECT_EQ(engine.lost, 0);
  expect_agreement(engine, reference.run, system.box, system.particles.n_local());
  std::printf("[ compared ] LAMMPS %.2f s, macromd %.2f s\n",
              std::chrono::duration<double>(middle - start).count(),
              std::chrono::duration<double>(end - middle).count());
}

EngineSettings settings() {
  EngineSettings s;
  s.dt = 0.005;
  s.skin = 0.3;
  return s;
}

// ---------------------------------------------------------------------------------------------

TEST(LammpsCrossCheck, Periodic2DLiquidMatchesEveryStep) {
  const auto lattice = Lattice<2>::with_density(LatticeKind::kHex, 0.8);
  System<2> system = lattice_system<2>(lattice, 32, {Boundary::kPeriodic, Boundary::kPeriodic}, 0.0,
                                       PairTable({Species{"lj", 1.0, 1.0, 1.0}}, 2.5));
  system.pairs.set(0, 0, PairParams{1.0, 1.0, 2.5});
  ASSERT_EQ(system.particles.n_local(), 2u * 32 * 32);
  assign_temperature(system, 1.0, 20211);
  expect_same_run(system, settings(), PressureFrom::kThermoPress);
}

TEST(LammpsCrossCheck, TwoSpeciesMixtureMatches) {
  // Masses 1 and 2.5; every pair set explicitly, the unlike one off the Lorentz-Berthelot rule
  // (which would give epsilon sqrt(0.5)), so that a mixing rule applied by mistake shows.
  PairTable pairs({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 2.5, 0.5, 1.2}}, 2.5);
  pairs.set(0, 0, PairParams{1.0, 1.0, 2.5});
  pairs.set(1, 1, PairParams{0.5, 1.2, 3.0});
  pairs.set(0, 1, PairParams{0.75, 1.1, 2.75});
  const auto lattice = Lattice<2>::with_density(LatticeKind::kHex, 0.7);
  System<2> system = lattice_system<2>(lattice, 26, {Boundary::kPeriodic, Boundary::kPeriodic}, 0.0,
                                       std::move(pairs));
  auto& p = system.particles;
  std::size_t n_b = 0;
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    p.species[i] = mix(static_cast<std::uint64_t>(p.id[i])) % 5 < 2 ? 1 : 0;  // ~40 % b
    n_b += p.species[i] == 1 ? 1 : 0;
  }
  ASSERT_GT(n_b, p.n_local() / 4);
  ASSERT_LT(n_b, p.n_local() / 2);
  assign_temperature(system, 1.0, 4242);
  expect_same_run(system, settings(), PressureFrom::kThermoPress);
}

TEST(LammpsCrossCheck, EveryPotentialInOneMixtureMatches) {
  // Three species whose six pairs use every potential: LAMMPS `pair_style hybrid` with lj/cut,
  // mie/cut, morse and zero (wca is lj/cut cut at 2^(1/6) sigma), all `pair_modify shift yes`.
  PairTable pairs(
      {Species{"a", 1.0, 1.0, 1.0}, Species{"b", 2.0, 0.8, 1.1}, Species{"c", 1.5, 1.0, 0.95}},
      2.5);
  using Given = std::vector<std::pair<std::string, double>>;
  const auto set = [&](int a, int b, std::string_view potential, const Given& given) {
    pairs.set(a, b, resolve_pair(potential, given, pairs(a, b), 2.5, false));
  };
  set(0, 0, "lj", {{"cutoff", 2.5}});
  set(1, 1, "mie", {{"n", 10.0}, {"m", 5.0}, {"cutoff", 2.6}});
  set(0, 1, "morse", {{"d0", 0.9}, {"alpha", 3.0}, {"r0", 1.15}, {"cutoff", 2.4}});
  set(0, 2, "wca", {{"epsilon", 1.0}, {"sigma", 1.0}});
  set(1, 2, "none", {});
  set(2, 2, "mie", {{"epsilon", 0.6}, {"n", 14.0}, {"m", 7.0}});
  const auto lattice = Lattice<2>::with_density(LatticeKind::kHex, 0.7);
  System<2> system = lattice_system<2>(lattice, 26, {Boundary::kPeriodic, Boundary::kPeriodic}, 0.0,
                                       std::move(pairs));
  auto& p = system.particles;
  std::array<std::size_t, 3> counts{};
  for (std::size_t i = 0; i < p.n_local(); ++i) {
    p.species[i] = static_cast<int>(mix(static_cast<std::uint64_t>(p.id[i])) % 3);
    ++counts[p.species[i]];
  }
  for (const std::size_t c : counts) ASSERT_GT(c, p.n_local() / 4);
  assign_temperature(system, 1.0, 31337);
  expect_same_run(system, settings(), PressureFrom::kThermoPress);
}

TEST(LammpsCrossCheck, ReflectingWallsMatch) {
  // A hot, dilute fcc crystal in 3D with reflecting walls on x and y and periodic z; its outer
  // layers start a quarter sigma from the walls, so many particles hit them within 100 steps.
  const std::array<Boundary, 3> walls = {Boundary::kReflecting, Boundary::kReflecting,
                                         Boundary::kPeriodic};
  const auto lattice = Lattice<3>::with_density(LatticeKind::kFcc, 0.5);
  System<3> system =
      lattice_system<3>(lattice, 6, walls, 0.25, PairTable({Species{"lj", 1.0, 1.0, 1.0}}, 2.5));
  system.pairs.set(0, 0, PairParams{1.0, 1.0, 2.5});
  assign_temperature(system, 2.0, 777);
  expect_same_run(system, settings(), PressureFrom::kCentreOfMass);

  // The same start with open faces instead of walls follows the same trajectory until a
  // particle first reaches a face, and then loses it: what it loses, the walls have reflected.
  System<3> open = system;
  open.box.boundary = {Boundary::kOpen, Boundary::kOpen, Boundary::kPeriodic};
  const Trajectory escaped = run_macromd(std::move(open), settings(), kSteps);
  std::printf("[ compared ] the open-faced run loses %lld of %zu particles\n",
              static_cast<long long>(escaped.lost), system.particles.n_local());
  EXPECT_GE(escaped.lost, 10) << "too few particles reach the walls for the test to mean much";
}

TEST(LammpsCrossCheck, Periodic3DFccLiquidMatchesEveryStep) {
  const auto lattice = Lattice<3>::with_density(LatticeKind::kFcc, 0.8442);
  System<3> system =
      lattice_system<3>(lattice, 7, {Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kPeriodic},
                        0.0, PairTable({Species{"lj", 1.0, 1.0, 1.0}}, 2.5));
  system.pairs.set(0, 0, PairParams{1.0, 1.0, 2.5});
  ASSERT_EQ(system.particles.n_local(), 4u * 7 * 7 * 7);
  assign_temperature(system, 1.44, 87287);
  expect_same_run(system, settings(), PressureFrom::kThermoPress);
}

}  // namespace
}  // namespace macromd
