// The LAMMPS dump trajectory writer: the exact text of a frame, then files written during a run
// and read back by MDAnalysis (Debian python3-mdanalysis 2.4.2, format LAMMPSDUMP, through
// traj_mdanalysis_read.py) and by LAMMPS itself (`lmp`, 29 Sep 2021: read_dump of one frame,
// written out again with write_dump at full precision).
#include "macromd/io/lammps_dump.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "io/trajectory_test_support.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;
using Q = TrajectoryQuantity;

TEST(DumpLammps, FrameTextHasTheNineHeaderLinesAndLammpsColumnNames) {
  System<2> s;
  s.box = {{{-2.0, 1.0}}, {{8.0, 9.5}}, {Boundary::kPeriodic, Boundary::kReflecting}};
  s.pairs = PairTable({Species{"metal", 1.0, 1.0, 1.0}, Species{"wall", 2.0, 1.0, 1.0}}, 2.5);
  s.groups = {Group<2>{}, Group<2>{}};
  s.particles.add({{0.5, 2.25}}, {{0, 0}}, 1, 7, 1);
  s.particles.add({{-1.0, 3.0}}, {{0, 0}}, 0, 3, 0);
  s.particles.f[0] = {1.5, -0.25};
  s.particles.f[1] = {2.0, 0.125};
  s.particles.pe = {-2.0, -1.0};
  s.particles.virial = {std::vector<double>{1, 2}, std::vector<double>{3, 4},
                        std::vector<double>{5, 6}};
  s.step = 40;
  std::array<std::vector<double>, 2> v = {std::vector<double>{0.5, 3.0},
                                          std::vector<double>{-0.5, 4.0}};
  StepInfo<2> info;
  info.velocity = &v;
  const std::vector<Q> columns = {Q::kId,    Q::kSpecies, Q::kPosition, Q::kVelocity,
                                  Q::kForce, Q::kGroup,   Q::kSpeed,    Q::kVirial};
  EXPECT_EQ(format_lammps_dump_frame(gather_frame(s, info, columns)),
            "ITEM: TIMESTEP\n40\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp ff pp\n"
            "-2 8\n1 9.5\n-0.5 0.5\n"
            "ITEM: ATOMS id type x y z vx vy vz fx fy fz group speed virial_xx virial_yy "
            "virial_xy\n"
            "3 1 -1 3 0 3 4 0 -0.25 0.125 0 1 5 2 4 6\n"
            "7 2 0.5 2.25 0 0.5 -0.5 0 1.5 2 0 2 0.7071067811865476 1 3 5\n");
}

TEST(DumpLammps, ThreeDimensionalBoundsAndVirialNames) {
  System<3> s;
  s.box = {{{0, 0, 0}}, {{4, 5, 6}}, {Boundary::kOpen, Boundary::kPeriodic, Boundary::kReflecting}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}}, 2.5);
  s.particles.add({{1, 2, 3}}, {{0, 0, 0}}, 0, 1);
  std::array<std::vector<double>, 3> v = {std::vector<double>{0}, std::vector<double>{0},
                                          std::vector<double>{0}};
  StepInfo<3> info;
  info.velocity = &v;
  const std::string text = format_lammps_dump_frame(
      gather_frame(s, info, std::vector<Q>{Q::kId, Q::kSpecies, Q::kPosition, Q::kVirial}));
  EXPECT_NE(text.find("ITEM: BOX BOUNDS ff pp ff\n0 4\n0 5\n0 6\n"), std::string::npos) << text;
  EXPECT_NE(text.find("ITEM: ATOMS id type x y z virial_xx virial_yy virial_zz virial_xy "
                      "virial_xz virial_yz\n1 1 1 2 3 0 0 0 0 0 0\n"),
            std::string::npos)
      << text;
}

const std::vector<Q> kColumns = {Q::kId,    Q::kSpecies, Q::kPosition,      Q::kVelocity,
                                 Q::kForce, Q::kGroup,   Q::kKineticEnergy, Q::kPotentialEnergy,
                                 Q::kSpeed, Q::kVirial};

template <int D>
[[nodiscard]] RunResult<D> write_run(System<D> system, const std::string& path) {
  std::vector<std::unique_ptr<Observer<D>>> writers;
  writers.push_back(std::make_unique<LammpsDumpTrajectory<D>>(10, path, kColumns));
  return run_with(std::move(system), std::move(writers), 10, 40);
}

template <int D>
void expect_mdanalysis_reads(const RunResult<D>& run, const std::string& path, const Vec<D>& lo,
                             const std::vector<double>& dimensions) {
  const Command c = run_script("traj_mdanalysis_read.py", fmt::format("'{}'", path));
  ASSERT_EQ(c.status, 0) << c.output;
  const ReaderOutput out = parse_reader_output(c.output, {});
  const std::size_t n = run.snapshots.front().particles.size();
  EXPECT_EQ(values(out.header, "n_frames"), std::vector<std::string>{"5"});
  EXPECT_EQ(values(out.header, "n_atoms"), std::vector<std::string>{std::to_string(n)});
  EXPECT_EQ(integers(values(out.header, "ids")), ids(run.snapshots.front()));
  std::vector<std::int64_t> types;
  for (const auto& [id, r] : run.snapshots.front().particles) types.push_back(r.species + 1);
  EXPECT_EQ(integers(values(out.header, "types")), types);
  ASSERT_EQ(out.frames.size(), run.snapshots.size());
  for (std::size_t k = 0; k < out.frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    const Block& b = out.frames[k];
    const Snapshot<D>& s = run.snapshots[k];
    EXPECT_EQ(std::stoll(values(b, "step").at(0)), s.step);
    expect_near_all(doubles(values(b, "dimensions")), dimensions, 1e-6, "dimensions");
    // MDAnalysis moves the box's lower corner to the origin, and keeps single precision.
    std::vector<double> shifted = by_id(s, &ParticleRecord<D>::x);
    for (std::size_t i = 0; i < shifted.size(); ++i)
      shifted[i] -= i % 3 < D ? lo[i % 3] : -0.5;  // 2D: z bounds -0.5 0.5
    expect_near_all(doubles(values(b, "positions")), shifted, 1e-6, "positions");
    expect_near_all(doubles(values(b, "velocities")), by_id(s, &ParticleRecord<D>::v), 1e-6,
                    "velocities");
    expect_near_all(doubles(values(b, "forces")), by_id(s, &ParticleRecord<D>::f), 1e-6, "forces");
  }
}

TEST(DumpLammps, MdanalysisReadsEveryFrameOf2DRun) {
  ASSERT_TRUE(python_module("MDAnalysis", "python3-mdanalysis"));
  TempDir dir;
  const std::string path = dir.file("trajectory.dump");
  const RunResult<2> run = write_run(small_system_2d(), path);
  expect_resorted(run);
  expect_mdanalysis_reads(run, path, Vec<2>{{-2.0, 1.0}}, {10, 8, 1, 90, 90, 90});
}

TEST(DumpLammps, MdanalysisReadsEveryFrameOf3DRun) {
  ASSERT_TRUE(python_module("MDAnalysis", "python3-mdanalysis"));
  TempDir dir;
  const std::string path = dir.file("trajectory.dump");
  const RunResult<3> run = write_run(small_system_3d(), path);
  expect_resorted(run);
  expect_mdanalysis_reads(run, path, Vec<3>{{0.0, -1.0, 0.5}}, {7, 7.5, 7, 90, 90, 90});
}

// LAMMPS reads the last frame with read_dump (`add keep` creates the atoms with the ids and types
// of the file; other columns are ignored; in 2D read_dump refuses the z fields) and
// writes it again with write_dump at 17 digits, unwrapped (xu: read_dump maps atoms that
// drifted past a periodic face since the last rebuild back into the box, with an image flag).
template <int D>
void expect_lammps_reads_last_frame(const RunResult<D>& run, const std::string& dir,
                                    const std::string& box_commands) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0)
    FAIL() << "the LAMMPS binary `lmp` is not on PATH; install it with: apt-get install lammps";
  const Snapshot<D>& last = run.snapshots.back();
  const std::string input = fmt::format(
      "units lj\natom_style atomic\n{}"
      "mass * 1.0\n"
      "read_dump trajectory.dump {} {} box yes add keep\n"
      "write_dump all custom lammps_out.dump id type xu yu zu vx vy vz modify sort id format "
      "float %.17g\n"
      "print \"macromd_atoms $(atoms)\"\n",
      box_commands, last.step, D == 2 ? "x y vx vy" : "x y z vx vy vz");
  {
    std::ofstream in(dir + "/in.read_dump");
    in << input;
  }
  const Command c =
      run_command(fmt::format("cd '{}' && lmp -in in.read_dump -log log.lammps -screen none", dir));
  const std::string log = read_text(dir + "/log.lammps");
  ASSERT_EQ(c.status, 0) << c.output << log;
  const std::size_t n = last.particles.size();
  EXPECT_NE(log.find(fmt::format("{} atoms in snapshot", n)), std::string::npos) << log;
  EXPECT_NE(log.find(fmt::format("{} atoms added", n)), std::string::npos) << log;
  EXPECT_NE(log.find(fmt::format("macromd_atoms {}", n)), std::string::npos) << log;

  // lammps_out.dump: 9 header lines, then id type xu yu zu vx vy vz sorted by id.
  std::istringstream lines(read_text(dir + "/lammps_out.dump"));
  std::string line;
  for (int k = 0; k < 9 && std::getline(lines, line); ++k) {
  }
  std::vector<std::int64_t> got_ids, got_types;
  std::vector<double> got_x, got_v;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::int64_t id = 0, type = 0;
    double a[6];
    w >> id >> type >> a[0] >> a[1] >> a[2] >> a[3] >> a[4] >> a[5];
    got_ids.push_back(id);
    got_types.push_back(type);
    got_x.insert(got_x.end(), a, a + 3);
    got_v.insert(got_v.end(), a + 3, a + 6);
  }
  EXPECT_EQ(got_ids, ids(last));
  std::vector<std::int64_t> types;
  for (const auto& [id, r] : last.particles) types.push_back(r.species + 1);
  EXPECT_EQ(got_types, types);
  expect_near_all(got_x, by_id(last, &ParticleRecord<D>::x), 1e-12, "positions");
  expect_near_all(got_v, by_id(last, &ParticleRecord<D>::v), 1e-12, "velocities");
}

TEST(DumpLammps, LammpsReadDumpReadsA2DFrame) {
  TempDir dir;
  const RunResult<2> run = write_run(small_system_2d(), dir.file("trajectory.dump"));
  expect_lammps_reads_last_frame(
      run, dir.str(),
      "dimension 2\nboundary p f p\nregion box block -2 8 1 9 -0.5 0.5\ncreate_box 2 box\n");
}

TEST(DumpLammps, LammpsReadDumpReadsA3DFrame) {
  TempDir dir;
  const RunResult<3> run = write_run(small_system_3d(), dir.file("trajectory.dump"));
  expect_lammps_reads_last_frame(
      run, dir.str(), "boundary p p f\nregion box block 0 7 -1 6.5 0.5 7.5\ncreate_box 2 box\n");
}

}  // namespace
}  // namespace macromd
