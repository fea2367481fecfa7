// Cross-check of every wall kind that has a LAMMPS counterpart (force/wall_kinds.hpp: lj93,
// lj126, harmonic) against LAMMPS (`lmp`, Debian package `lammps`): the same 3D configuration
// near a `zlo` wall, its `fix wall/...` with the same epsilon, sigma and cutoff and no pair
// interaction (`pair_style zero`), `run 0`; the total wall energy (LAMMPS shifts it to zero at
// the cutoff as macromd does), the force on every atom and the force on the wall must agree to
// round-off. A kind added to the registry with a LAMMPS fix is checked here without a new test.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "macromd/force/wall_force.hpp"
#include "macromd/force/wall_kinds.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

constexpr double kEpsilon = 1.3, kSigma = 0.9, kCutoff = 2.4, kWallZ = 0.0;

void expect_matches_lammps(const WallKindSpec& kind) {
  // 40 atoms at random heights 0.6 to 3.0 above the wall: most within the cutoff, some beyond.
  System<3> s;
  s.box = {{{0.0, 0.0, 0.0}},
           {{10.0, 10.0, 10.0}},
           {Boundary::kPeriodic, Boundary::kPeriodic, Boundary::kReflecting}};
  s.pairs = PairTable({Species{"a"}}, 2.5);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 40; ++i)
    s.particles.add(Vec<3>{{10.0 * u(gen), 10.0 * u(gen), 0.6 + 2.4 * u(gen)}}, Vec<3>{}, 0, i + 1);
  Wall wall;
  wall.name = "floor";
  wall.axis = 2;
  wall.position = kWallZ;
  wall.side = WallSide::kLo;
  wall.law = kind.law;
  wall.epsilon = kEpsilon;
  wall.sigma = kSigma;
  wall.cutoff = kCutoff;
  s.walls.push_back(wall);
  s.particles.resize_owned_columns();
  WallForce<3>().compute(s, NeighborList<3>(2.5, 0.3), true);
  double energy = 0.0;
  for (const double e : s.particles.pe) energy += e;

  const testing::TempDir dir("macromd_wall_lammps_" + std::string(kind.name));
  {
    std::ofstream data(dir.path() / "atoms.data");
    data << "wall cross-check\n\n40 atoms\n1 atom types\n\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo "
            "zhi\n\nMasses\n\n1 1.0\n\nAtoms # atomic\n\n";
    for (std::size_t i = 0; i < 40; ++i)
      data << fmt::format("{} 1 {:.17g} {:.17g} {:.17g}\n", s.particles.id[i], s.particles.x[0][i],
                          s.particles.x[1][i], s.particles.x[2][i]);
    std::ofstream in(dir.path() / "in.wall");
    in << fmt::format(
        "units lj\natom_style atomic\nboundary p p f\nread_data atoms.data\npair_style zero "
        "2.5\npair_coeff * *\nfix w all {} zlo {} {:.17g} {:.17g} {:.17g}\n"
        "thermo_style custom step f_w f_w[1]\nthermo_modify norm no format float %.17g\n"
        "dump d all custom 1 forces.dump id fx fy fz\ndump_modify d format float %.17g\nrun 0\n",
        kind.lammps_fix, kWallZ, kEpsilon, kSigma, kCutoff);
  }
  const std::string command =
      fmt::format("cd '{}' && lmp -in in.wall -log log.lammps -screen none > lmp.out 2>&1",
                  dir.path().string());
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << dir.path();

  // The thermo line after the "Step f_w f_w[1]" header.
  std::ifstream log(dir.path() / "log.lammps");
  std::string line;
  double lammps_energy = NAN, lammps_wall_force = NAN;
  while (std::getline(log, line))
    if (line.find("Step") != std::string::npos && line.find("f_w") != std::string::npos) {
      std::getline(log, line);
      std::istringstream row(line);
      long step = 0;
      row >> step >> lammps_energy >> lammps_wall_force;
      break;
    }
  ASSERT_TRUE(std::isfinite(lammps_energy)) << "no thermo row in " << dir.path();
  EXPECT_NEAR(energy, lammps_energy, 1e-12 * std::abs(lammps_energy));
  EXPECT_NEAR(s.walls[0].force, lammps_wall_force, 1e-12 * std::abs(lammps_wall_force));

  std::ifstream dump(dir.path() / "forces.dump");
  while (std::getline(dump, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
  }
  std::map<std::int64_t, std::array<double, 3>> lammps_force;
  std::int64_t id = 0;
  std::array<double, 3> f{};
  while (dump >> id >> f[0] >> f[1] >> f[2]) lammps_force[id] = f;
  ASSERT_EQ(lammps_force.size(), 40u);
  int felt = 0;
  for (std::size_t i = 0; i < 40; ++i) {
    const auto& ref = lammps_force.at(s.particles.id[i]);
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(s.particles.f[d][i], ref[d], 1e-12 * std::max(1.0, std::abs(ref[d])))
          << "atom " << s.particles.id[i];
    felt += ref[2] != 0.0;
  }
  EXPECT_GT(felt, 25) << "most atoms should be within the cutoff";
  EXPECT_LT(felt, 40) << "some atoms should be beyond it";
}

TEST(WallLammps, EveryKindWithALammpsFixMatchesItsEnergyAndForces) {
  ASSERT_EQ(std::system("command -v lmp > /dev/null 2>&1"), 0)
      << "the LAMMPS binary `lmp` is not on PATH (apt-get install lammps; scripts/setup does)";
  int checked = 0;
  for (const WallKindSpec& kind : wall_kinds()) {
    if (kind.lammps_fix.empty()) continue;
    SCOPED_TRACE(kind.lammps_fix);
    expect_matches_lammps(kind);
    ++checked;
  }
  EXPECT_GE(checked, 3) << "lj93, lj126 and harmonic have LAMMPS counterparts";
}

}  // namespace
}  // namespace macromd
