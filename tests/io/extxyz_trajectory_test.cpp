// The extended XYZ trajectory writer: frames appended to one file, particles sorted by id across
// re-sorts, and the file read back by ASE (Debian python3-ase 3.22.1, through traj_ase_read.py)
// with the same positions, cell, pbc and frame count; also by our own reader, bit for bit.
#include "macromd/io/extxyz_trajectory.hpp"

#include <gtest/gtest.h>

#include "io/trajectory_test_support.hpp"
#include "macromd/io/extxyz.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;
using Q = TrajectoryQuantity;

const std::vector<Q> kAllColumns = {
    Q::kId,    Q::kSpecies,       Q::kGroup,           Q::kPosition, Q::kVelocity,
    Q::kForce, Q::kKineticEnergy, Q::kPotentialEnergy, Q::kSpeed,    Q::kVirial};

template <int D>
[[nodiscard]] RunResult<D> write_run(System<D> system, const std::string& path,
                                     const std::vector<Q>& columns) {
  std::vector<std::unique_ptr<Observer<D>>> writers;
  writers.push_back(std::make_unique<ExtxyzTrajectory<D>>(10, path, columns));
  return run_with(std::move(system), std::move(writers), 10, 40);
}

TEST(TrajectoryExtxyz, SpeciesLabelsAreNamesOnlyWhenAllAreChemicalSymbols) {
  EXPECT_EQ(ase_species_labels({"Cu", "O", "Ar"}), (std::vector<std::string>{"Cu", "O", "Ar"}));
  EXPECT_EQ(ase_species_labels({"metal", "wall"}), (std::vector<std::string>{"X", "X"}));
  // "B" alone would read as boron: one label that is no element turns all of them to X.
  EXPECT_EQ(ase_species_labels({"A", "B"}), (std::vector<std::string>{"X", "X"}));
  EXPECT_EQ(ase_species_labels({"cu"}), (std::vector<std::string>{"X"}));  // ASE would say Cu
}

TEST(TrajectoryExtxyz, FinishRenamesThePartFileAndFramesAreSortedByIdAcrossResorts) {
  TempDir dir;
  const std::string path = dir.file("trajectory.extxyz");
  std::vector<std::unique_ptr<Observer<2>>> writers;
  auto writer = std::make_unique<ExtxyzTrajectory<2>>(10, path, kAllColumns);
  EXPECT_TRUE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(path));
  writers.push_back(std::move(writer));
  const RunResult<2> run = run_with(small_system_2d(), std::move(writers), 10, 40);
  expect_resorted(run);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));

  // Our own reader: every value bit for bit, in id order, in every frame.
  const std::vector<XyzFrame> frames = read_extxyz(path);
  ASSERT_EQ(frames.size(), run.snapshots.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    const XyzFrame& f = frames[k];
    const Snapshot<2>& s = run.snapshots[k];
    ASSERT_EQ(f.n, s.particles.size());
    EXPECT_EQ(f.info.at("Step"), std::to_string(s.step));
    EXPECT_EQ(std::stod(f.info.at("Time")), s.time);
    EXPECT_EQ(f.info.at("Origin"), "-2.0 1.0 0.0");
    EXPECT_EQ(f.lattice, (std::array<double, 9>{10, 0, 0, 0, 8, 0, 0, 0, 1}));
    EXPECT_EQ(f.pbc, (std::array<bool, 3>{true, false, false}));
    std::vector<std::string> properties;
    for (const XyzColumn& c : f.columns)
      properties.push_back(fmt::format("{}:{}:{}", c.name, c.type, c.width));
    EXPECT_EQ(properties,
              (std::vector<std::string>{"species:S:1", "type_name:S:1", "pos:R:3", "id:I:1",
                                        "group:S:1", "velo:R:3", "forces:R:3", "kinetic_energy:R:1",
                                        "potential_energy:R:1", "speed:R:1", "virial:R:3"}));
    EXPECT_EQ(f.find("id")->integer, ids(s));
    EXPECT_EQ(f.find("pos")->real, by_id(s, &ParticleRecord<2>::x));
    EXPECT_EQ(f.find("velo")->real, by_id(s, &ParticleRecord<2>::v));
    EXPECT_EQ(f.find("forces")->real, by_id(s, &ParticleRecord<2>::f));
    std::size_t i = 0;
    for (const auto& [id, r] : s.particles) {
      EXPECT_EQ(f.find("species")->text[i], "X");
      EXPECT_EQ(f.find("type_name")->text[i], r.species == 0 ? "metal" : "wall");
      EXPECT_EQ(f.find("group")->text[i], r.group == 0 ? "all" : "slab_top");
      const double v2 = r.v[0] * r.v[0] + r.v[1] * r.v[1];
      EXPECT_DOUBLE_EQ(f.find("kinetic_energy")->real[i], 0.5 * r.mass * v2);
      EXPECT_DOUBLE_EQ(f.find("speed")->real[i], std::sqrt(v2));
      EXPECT_EQ(f.find("potential_energy")->real[i], r.pe);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(f.find("virial")->real[3 * i + c], r.virial[c]);
      ++i;
    }
  }
}

// What ASE made of one frame, against what the system held.
template <int D>
void expect_ase_frame(const Block& b, const Snapshot<D>& s, const std::vector<double>& cell,
                      const std::vector<std::string>& pbc) {
  const std::size_t n = s.particles.size();
  EXPECT_EQ(values(b, "natoms"), std::vector<std::string>{std::to_string(n)});
  EXPECT_EQ(doubles(values(b, "cell")), cell);
  EXPECT_EQ(values(b, "pbc"), pbc);
  expect_near_all(doubles(values(b, "positions")), by_id(s, &ParticleRecord<D>::x), 1e-12,
                  "positions");
  expect_near_all(doubles(values(b, "forces")), by_id(s, &ParticleRecord<D>::f), 1e-12, "forces");
  const std::vector<std::string>& velo = values(b, "array:velo");
  ASSERT_GE(velo.size(), 2u);
  EXPECT_EQ(velo[1], "3");  // columns
  expect_near_all(doubles({velo.begin() + 2, velo.end()}), by_id(s, &ParticleRecord<D>::v), 1e-12,
                  "velo");
  const std::vector<std::string>& id = values(b, "array:id");
  ASSERT_GE(id.size(), 2u);
  EXPECT_EQ(integers({id.begin() + 2, id.end()}), ids(s));
  EXPECT_EQ(std::stod(values(b, "info:Time").at(0)), s.time);
  EXPECT_EQ(std::stoll(values(b, "info:Step").at(0)), s.step);
}

TEST(TrajectoryExtxyz, AseReadsEveryFrameOf2DRunWithCellPbcAndNames) {
  ASSERT_TRUE(python_module("ase.io", "python3-ase"));
  TempDir dir;
  const std::string path = dir.file("trajectory.extxyz");
  const RunResult<2> run = write_run(small_system_2d(), path, kAllColumns);
  expect_resorted(run);
  const Command c = run_script("traj_ase_read.py", fmt::format("'{}'", path));
  ASSERT_EQ(c.status, 0) << c.output;
  const ReaderOutput out = parse_reader_output(c.output, {"array", "info"});
  EXPECT_EQ(values(out.header, "frames"), std::vector<std::string>{"5"});
  ASSERT_EQ(out.frames.size(), run.snapshots.size()) << c.output;
  for (std::size_t k = 0; k < out.frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    const Block& b = out.frames[k];
    expect_ase_frame(b, run.snapshots[k], {10, 0, 0, 0, 8, 0, 0, 0, 1}, {"T", "F", "F"});
    const std::vector<std::string> symbols(run.snapshots[k].particles.size(), "X");
    EXPECT_EQ(values(b, "symbols"), symbols);
    std::vector<std::string> names;
    for (const auto& [id, r] : run.snapshots[k].particles)
      names.push_back(r.species == 0 ? "metal" : "wall");
    const std::vector<std::string>& type_name = values(b, "array:type_name");
    ASSERT_GE(type_name.size(), 2u);
    EXPECT_EQ(std::vector<std::string>(type_name.begin() + 2, type_name.end()), names);
    EXPECT_EQ(doubles(values(b, "info:Origin")), (std::vector<double>{-2, 1, 0}));
    const std::vector<std::string>& virial = values(b, "array:virial");
    ASSERT_FALSE(virial.empty());
    EXPECT_EQ(virial[1], "3");
  }
}

TEST(TrajectoryExtxyz, AseReadsEveryFrameOf3DRunWithChemicalSymbols) {
  ASSERT_TRUE(python_module("ase.io", "python3-ase"));
  TempDir dir;
  const std::string path = dir.file("trajectory.extxyz");
  const RunResult<3> run = write_run(small_system_3d(), path, kAllColumns);
  expect_resorted(run);
  const Command c = run_script("traj_ase_read.py", fmt::format("'{}'", path));
  ASSERT_EQ(c.status, 0) << c.output;
  const ReaderOutput out = parse_reader_output(c.output, {"array", "info"});
  ASSERT_EQ(out.frames.size(), run.snapshots.size()) << c.output;
  for (std::size_t k = 0; k < out.frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    const Block& b = out.frames[k];
    expect_ase_frame(b, run.snapshots[k], {7, 0, 0, 0, 7.5, 0, 0, 0, 7}, {"T", "T", "F"});
    std::vector<std::string> symbols;
    for (const auto& [id, r] : run.snapshots[k].particles)
      symbols.push_back(r.species == 0 ? "Ar" : "Cu");
    EXPECT_EQ(values(b, "symbols"), symbols);
    EXPECT_EQ(doubles(values(b, "info:Origin")), (std::vector<double>{0, -1, 0.5}));
    const std::vector<std::string>& virial = values(b, "array:virial");
    ASSERT_FALSE(virial.empty());
    EXPECT_EQ(virial[1], "6");
  }
}

TEST(TrajectoryExtxyz, PositionsOnlyWriterNeedsNoTallyAndStillWritesSpeciesForAse) {
  TempDir dir;
  const std::string path = dir.file("positions.extxyz");
  ExtxyzTrajectory<3> writer(0, path, {Q::kPosition});
  EXPECT_FALSE(writer.needs_state());
  System<3> s = small_system_3d();
  s.particles.resize_owned_columns();
  writer.observe(s, StepInfo<3>{});  // no velocities on an untallied step
  writer.finish(s);
  const std::vector<XyzFrame> frames = read_extxyz(path);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].columns.size(), 3u);
  EXPECT_EQ(frames[0].columns[0].name, "species");
  EXPECT_EQ(frames[0].columns[1].name, "type_name");
  EXPECT_EQ(frames[0].columns[2].name, "pos");
}

}  // namespace
}  // namespace macromd
