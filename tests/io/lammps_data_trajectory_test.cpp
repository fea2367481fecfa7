// Frames exported as LAMMPS data files (format lammps-data): LAMMPS itself (`lmp`, 29 Sep 2021)
// reads each exported frame with read_data, takes the pair style from in.settings, and its
// potential energy equals ours to 1e-9 relative; the files read back bit for bit; final = true
// keeps one final.data.
#include "macromd/io/lammps_data_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "io/trajectory_test_support.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/trajectory_factory.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;
using Q = TrajectoryQuantity;

const std::vector<Q> kColumns = {Q::kId, Q::kSpecies, Q::kPosition, Q::kVelocity};

template <int D>
[[nodiscard]] RunResult<D> write_run(System<D> system, const std::string& folder, bool final_only) {
  std::vector<std::unique_ptr<Observer<D>>> writers;
  writers.push_back(std::make_unique<LammpsDataTrajectory<D>>(10, folder, final_only, kColumns));
  return run_with(std::move(system), std::move(writers), 10, 20);
}

// One lmp run over every frame (`clear` between them): the commands in.settings asks for
// before read_data, then read_data, include in.settings, run 0; the total potential energy of
// each is printed at 17 digits.
template <int D>
[[nodiscard]] std::vector<double> lammps_energies(const std::string& folder,
                                                  const std::vector<std::string>& files,
                                                  const std::string& boundary) {
  std::string in;
  for (const std::string& f : files)
    in += fmt::format(
        "clear\nunits lj\ndimension {}\nboundary {}\natom_style atomic\nread_data {}\n"
        "include in.settings\nthermo_style custom step pe\n"
        "thermo_modify norm no format float %.17g\nrun 0\n",
        D, boundary, f);
  {
    std::ofstream out(folder + "/in.check");
    out << in;
  }
  const Command c =
      run_command(fmt::format("cd '{}' && lmp -in in.check -log log.check -screen none", folder));
  const std::string log = read_text(folder + "/log.check");
  EXPECT_EQ(c.status, 0) << c.output << log;
  // Only the warning that nothing moves (run 0 without fixes) is expected.
  const std::regex other_warning(R"(WARNING: (?!No fixes defined))");
  EXPECT_FALSE(std::regex_search(log, other_warning)) << log;
  std::vector<double> energies;
  const std::regex row(R"(Step\s+PotEng\s*\n\s*0\s+(\S+))");
  for (auto it = std::sregex_iterator(log.begin(), log.end(), row); it != std::sregex_iterator();
       ++it)
    energies.push_back(std::stod((*it)[1]));
  return energies;
}

template <int D>
void expect_lammps_reproduces_energy(System<D> system, const std::string& boundary) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0)
    FAIL() << "the LAMMPS binary `lmp` is not on PATH; install it with: apt-get install lammps";
  TempDir dir;
  const std::string folder = dir.file("lammps");
  const RunResult<D> run = write_run(std::move(system), folder, false);
  ASSERT_EQ(run.snapshots.size(), 3u);
  std::vector<std::string> files;
  for (const Snapshot<D>& s : run.snapshots) files.push_back(lammps_data_frame_name(s.step));
  EXPECT_TRUE(fs::exists(folder + "/in.settings"));
  const std::vector<double> lammps = lammps_energies<D>(folder, files, boundary);
  ASSERT_EQ(lammps.size(), run.snapshots.size());
  for (std::size_t k = 0; k < lammps.size(); ++k) {
    const Snapshot<D>& s = run.snapshots[k];
    double ours = 0.0;
    for (const auto& [id, r] : s.particles) ours += r.pe;
    ASSERT_GT(std::abs(ours), 1.0) << "the test needs pairs within the cutoff";
    EXPECT_LE(std::abs(lammps[k] - ours), 1e-9 * std::abs(ours))
        << "step " << s.step << ": LAMMPS " << lammps[k] << ", macromd " << ours;
    std::printf("step %lld: potential energy macromd %.17g, LAMMPS %.17g, relative %.2g\n",
                static_cast<long long>(s.step), ours, lammps[k], std::abs(lammps[k] / ours - 1));

    // Our own reader gets every bit back: positions, types, velocities, masses.
    const LammpsData data = read_lammps_data(folder + "/" + files[k]);
    ASSERT_EQ(data.atoms.size(), s.particles.size());
    std::size_t i = 0;
    for (const auto& [id, r] : s.particles) {
      const LammpsAtom& a = data.atoms[i];
      EXPECT_EQ(a.id, id);
      EXPECT_EQ(a.type, r.species + 1);
      for (int d = 0; d < D; ++d) {
        EXPECT_EQ(a.x[d], r.x[d]);
        EXPECT_EQ(data.velocities[i][d], r.v[d]);
      }
      EXPECT_EQ(data.masses[static_cast<std::size_t>(a.type - 1)], r.mass);
      ++i;
    }
  }
}

TEST(LammpsDataExport, LammpsReproducesOurPotentialEnergyIn2D) {
  expect_lammps_reproduces_energy(small_system_2d(), "p f p");
}

TEST(LammpsDataExport, LammpsReproducesOurPotentialEnergyIn3D) {
  expect_lammps_reproduces_energy(small_system_3d(), "p p f");
}

TEST(LammpsDataExport, SettingsListEveryPairExplicitlyWithShift) {
  System<2> s = small_system_2d();
  s.pairs.set(0, 1, PairParams{0.25, 1.1, 3.0});
  const std::string text = lammps_settings<2>(s.pairs, s.box);
  EXPECT_NE(text.find("pair_style lj/cut 3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("pair_coeff 1 1 1 1 2.5  # metal metal\n"), std::string::npos) << text;
  EXPECT_NE(text.find("pair_coeff 1 2 0.25 1.1000000000000001 3  # metal wall\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("pair_coeff 2 2 0.5 1.2 3  # wall wall\n"), std::string::npos) << text;
  EXPECT_NE(text.find("pair_modify shift yes\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#   boundary p f p\n"), std::string::npos) << text;
  EXPECT_NE(text.find("wall/reflect ylo EDGE yhi EDGE"), std::string::npos) << text;
}

TEST(LammpsDataExport, FinalKeepsOneFileWithTheLastFrame) {
  TempDir dir;
  const std::string folder = dir.file("out");
  const RunResult<2> run = write_run(small_system_2d(), folder, true);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"final.data", "in.settings"}));
  const LammpsData data = read_lammps_data(folder + "/final.data");
  EXPECT_NE(data.title.find("step 20 "), std::string::npos) << data.title;
  ASSERT_EQ(data.atoms.size(), run.snapshots.back().particles.size());
  EXPECT_EQ(data.atoms.front().x[0], run.snapshots.back().particles.begin()->second.x[0]);
}

TEST(LammpsDataExport, FactoryRefusesColumnsADataFileCannotHoldAndBadOptions) {
  OutputSpec spec;
  spec.format = "lammps-data";
  spec.every = 10;
  spec.columns = {"id", "position", "force"};
  try {
    (void)trajectory_file(spec);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "a lammps-data trajectory cannot hold column 'force'");
  }
  spec.columns = {"id", "position"};
  EXPECT_EQ(trajectory_file(spec), "lammps");
  spec.options["final"] = "1";
  EXPECT_THROW((void)trajectory_file(spec), InputError);
  spec.options["final"] = "true";
  spec.options["compression"] = "1";
  EXPECT_THROW((void)trajectory_file(spec), InputError);
}

}  // namespace
}  // namespace macromd
