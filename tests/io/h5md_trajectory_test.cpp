// The H5MD trajectory writer: files written during a run and read back by h5py (Debian
// python3-h5py 3.7: the H5MD 1.1 layout, every dataset bit for bit) and by MDAnalysis's H5MD
// reader (python3-mdanalysis 2.4.2, 3D only: it refuses other dimensions), both through
// traj_h5py_read.py; lost particles; compression; and no file under the final name before
// finish().
#include "macromd/io/h5md_trajectory.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "io/trajectory_test_support.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/trajectory_factory.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;
using Q = TrajectoryQuantity;

const std::vector<Q> kColumns = {Q::kId,    Q::kSpecies, Q::kPosition,      Q::kVelocity,
                                 Q::kForce, Q::kGroup,   Q::kKineticEnergy, Q::kPotentialEnergy,
                                 Q::kSpeed, Q::kVirial};

template <int D>
[[nodiscard]] RunResult<D> write_run(System<D> system, const std::string& path,
                                     int compression = 0) {
  std::vector<std::unique_ptr<Observer<D>>> writers;
  writers.push_back(std::make_unique<H5mdTrajectory<D>>(10, path, kColumns, compression));
  return run_with(std::move(system), std::move(writers), 10, 40);
}

[[nodiscard]] ReaderOutput read_h5py(const std::string& path) {
  const Command c = run_script("traj_h5py_read.py", fmt::format("'{}'", path));
  EXPECT_EQ(c.status, 0) << c.output;
  return parse_reader_output(c.output,
                             {"fixed", "series", "maxshape", "chunks", "compression", "shuffle"});
}

template <int D>
[[nodiscard]] std::vector<double> scalars_by_id(const Snapshot<D>& s,
                                                double (*f)(const ParticleRecord<D>&)) {
  std::vector<double> out;
  for (const auto& [id, r] : s.particles) out.push_back(f(r));
  return out;
}

template <int D>
void expect_h5py_reads(const RunResult<D>& run, const std::string& path, const System<D>& start,
                       const std::vector<std::string>& boundary) {
  const ReaderOutput out = read_h5py(path);
  const Block& h = out.header;
  const std::size_t n = run.snapshots.front().particles.size();
  const std::string frames = std::to_string(run.snapshots.size());
  EXPECT_EQ(values(h, "h5md_version"), (std::vector<std::string>{"1", "1"}));
  EXPECT_EQ(values(h, "creator").at(0), "macromd");
  EXPECT_EQ(values(h, "dimension"), std::vector<std::string>{std::to_string(D)});
  EXPECT_EQ(values(h, "boundary"), boundary);
  std::vector<double> lo, edges(D * D, 0.0);
  for (int d = 0; d < D; ++d) {
    lo.push_back(start.box.lo[d]);
    edges[d * D + d] = start.box.length(d);
  }
  expect_near_all(doubles(values(h, "box_lo")), lo, 0.0, "box_lo");
  std::vector<std::string> names;
  for (const Species& s : start.pairs.species()) names.push_back(s.name);
  EXPECT_EQ(values(h, "species_names"), names);

  std::vector<double> species, mass, group;
  for (const auto& [id, r] : run.snapshots.front().particles) {
    species.push_back(r.species);
    mass.push_back(r.mass);
    group.push_back(r.group);
  }
  expect_near_all(doubles(values(h, "fixed:species")), species, 0.0, "species");
  expect_near_all(doubles(values(h, "fixed:mass")), mass, 0.0, "mass");
  expect_near_all(doubles(values(h, "fixed:group")), group, 0.0, "group");

  // Time series: extendible along time, one frame per chunk.
  const std::string nn = std::to_string(n), dd = std::to_string(D);
  const std::map<std::string, std::vector<std::string>> shapes = {
      {"edges", {frames, dd, dd}},
      {"position", {frames, nn, dd}},
      {"velocity", {frames, nn, dd}},
      {"force", {frames, nn, dd}},
      {"id", {frames, nn}},
      {"kinetic_energy", {frames, nn}},
      {"potential_energy", {frames, nn}},
      {"speed", {frames, nn}},
      {"virial", {frames, nn, std::to_string(kSymComponents<D>)}}};
  for (const auto& [name, shape] : shapes) {
    SCOPED_TRACE(name);
    EXPECT_EQ(values(h, "series:" + name), shape);
    std::vector<std::string> max = shape, chunk = shape;
    max[0] = "None";
    chunk[0] = "1";
    EXPECT_EQ(values(h, "maxshape:" + name), max);
    EXPECT_EQ(values(h, "chunks:" + name), chunk);
    EXPECT_EQ(values(h, "compression:" + name), std::vector<std::string>{"none"});
  }

  ASSERT_EQ(out.frames.size(), run.snapshots.size());
  for (std::size_t k = 0; k < out.frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    const Block& b = out.frames[k];
    const Snapshot<D>& s = run.snapshots[k];
    for (const auto& [name, shape] : shapes) {
      EXPECT_EQ(std::stoll(values(b, name + "_step").at(0)), s.step) << name;
      EXPECT_EQ(std::stod(values(b, name + "_time").at(0)), s.time) << name;
    }
    // Binary doubles: equal to the last bit.
    expect_near_all(doubles(values(b, "edges")), edges, 0.0, "edges");
    EXPECT_EQ(integers(values(b, "id")), ids(s));
    expect_near_all(doubles(values(b, "position")), by_id(s, &ParticleRecord<D>::x, D), 0.0,
                    "position");
    expect_near_all(doubles(values(b, "velocity")), by_id(s, &ParticleRecord<D>::v, D), 0.0,
                    "velocity");
    expect_near_all(doubles(values(b, "force")), by_id(s, &ParticleRecord<D>::f, D), 0.0, "force");
    expect_near_all(doubles(values(b, "potential_energy")),
                    scalars_by_id<D>(s, [](const ParticleRecord<D>& r) { return r.pe; }), 0.0,
                    "potential_energy");
    std::vector<double> ke, virial;
    for (const auto& [id, r] : s.particles) {
      double v2 = 0.0;
      for (int d = 0; d < D; ++d) v2 += r.v[d] * r.v[d];
      ke.push_back(0.5 * r.mass * v2);
      virial.insert(virial.end(), r.virial.begin(), r.virial.end());
    }
    expect_near_all(doubles(values(b, "kinetic_energy")), ke, 1e-15, "kinetic_energy");
    expect_near_all(doubles(values(b, "virial")), virial, 0.0, "virial");
  }
}

TEST(H5md, H5pyReadsTheH5md11LayoutAndEvery2DFrameBitForBit) {
  ASSERT_TRUE(python_module("h5py", "python3-h5py"));
  TempDir dir;
  const std::string path = dir.file("trajectory.h5");
  const System<2> start = small_system_2d();
  const RunResult<2> run = write_run(start, path);
  expect_resorted(run);
  EXPECT_FALSE(fs::exists(path + ".part"));
  expect_h5py_reads(run, path, start, {"periodic", "none"});
}

TEST(H5md, H5pyReadsEvery3DFrameBitForBit) {
  ASSERT_TRUE(python_module("h5py", "python3-h5py"));
  TempDir dir;
  const std::string path = dir.file("trajectory.h5");
  const System<3> start = small_system_3d();
  const RunResult<3> run = write_run(start, path);
  expect_resorted(run);
  expect_h5py_reads(run, path, start, {"periodic", "periodic", "none"});
}

TEST(H5md, MdanalysisReadsEvery3DFrame) {
  ASSERT_TRUE(python_module("MDAnalysis.coordinates.H5MD", "python3-mdanalysis python3-h5py"));
  TempDir dir;
  const std::string path = dir.file("trajectory.h5");
  const RunResult<3> run = write_run(small_system_3d(), path);
  const Command c = run_script("traj_h5py_read.py", fmt::format("--mdanalysis '{}'", path));
  ASSERT_EQ(c.status, 0) << c.output;
  const ReaderOutput out = parse_reader_output(c.output, {});
  EXPECT_EQ(values(out.header, "n_frames"), std::vector<std::string>{"5"});
  EXPECT_EQ(values(out.header, "n_atoms"),
            std::vector<std::string>{std::to_string(run.snapshots[0].particles.size())});
  ASSERT_EQ(out.frames.size(), run.snapshots.size());
  for (std::size_t k = 0; k < out.frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("frame {}", k));
    const Block& b = out.frames[k];
    const Snapshot<3>& s = run.snapshots[k];
    EXPECT_EQ(std::stoll(values(b, "step").at(0)), s.step);
    EXPECT_NEAR(std::stod(values(b, "time").at(0)), s.time, 1e-12);
    // MDAnalysis keeps single precision; positions are absolute (no shift, unlike its dump
    // reader).
    expect_near_all(doubles(values(b, "dimensions")), {7, 7.5, 7, 90, 90, 90}, 1e-6, "box");
    expect_near_all(doubles(values(b, "positions")), by_id(s, &ParticleRecord<3>::x), 1e-6,
                    "positions");
    expect_near_all(doubles(values(b, "velocities")), by_id(s, &ParticleRecord<3>::v), 1e-6,
                    "velocities");
    expect_near_all(doubles(values(b, "forces")), by_id(s, &ParticleRecord<3>::f), 1e-6, "forces");
  }
}

// Three particles, then the one with id 5 gone (lost through an open face), then a particle
// the first frame did not have.
TEST(H5md, ALostParticleLeavesItsSlotWithIdMinusOneAndNaN) {
  ASSERT_TRUE(python_module("h5py", "python3-h5py"));
  TempDir dir;
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{10.0, 10.0}}, {Boundary::kOpen, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 2.0, 1.0, 1.0}}, 2.5);
  s.particles.add({{1, 2}}, {{0, 0}}, 0, 9);
  s.particles.add({{3, 4}}, {{0, 0}}, 1, 5);
  s.particles.add({{5, 6}}, {{0, 0}}, 0, 2);
  std::array<std::vector<double>, 2> v = {std::vector<double>{0.5, 1.5, 2.5},
                                          std::vector<double>{-0.5, -1.5, -2.5}};
  StepInfo<2> info;
  info.velocity = &v;
  const std::string path = dir.file("lost.h5");
  H5mdTrajectory<2> writer(1, path, {Q::kPosition, Q::kVelocity}, 0);
  writer.observe(s, info);

  System<2> fewer = s;
  fewer.step = 1;
  fewer.particles = Particles<2>();
  fewer.particles.add({{1.5, 2}}, {{0, 0}}, 0, 9);
  fewer.particles.add({{5.5, 6}}, {{0, 0}}, 0, 2);
  std::array<std::vector<double>, 2> v2 = {std::vector<double>{0.5, 2.5},
                                           std::vector<double>{-0.5, -2.5}};
  info.velocity = &v2;
  writer.observe(fewer, info);
  EXPECT_FALSE(fs::exists(path)) << "an unfinished H5MD file is under its final name";
  EXPECT_TRUE(fs::exists(path + ".part"));

  System<2> newcomer = fewer;
  newcomer.step = 2;
  newcomer.particles.add({{7, 7}}, {{0, 0}}, 0, 4);
  std::array<std::vector<double>, 2> v3 = {std::vector<double>{0, 0, 0},
                                           std::vector<double>{0, 0, 0}};
  info.velocity = &v3;
  try {
    writer.observe(newcomer, info);
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 4 was not in the first frame"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("lost.h5"), std::string::npos) << e.what();
  }
  writer.finish(s);  // after a failure: left as .part
  EXPECT_FALSE(fs::exists(path));
  fs::rename(path + ".part", path);

  const ReaderOutput out = read_h5py(path);
  EXPECT_EQ(values(out.header, "fixed:species"), (std::vector<std::string>{"0", "1", "0"}));
  ASSERT_EQ(out.frames.size(), 2u);
  EXPECT_EQ(values(out.frames[0], "id"), (std::vector<std::string>{"2", "5", "9"}));
  EXPECT_EQ(values(out.frames[1], "id"), (std::vector<std::string>{"2", "-1", "9"}));
  EXPECT_EQ(values(out.frames[1], "position"),
            (std::vector<std::string>{"5.5", "6.0", "nan", "nan", "1.5", "2.0"}));
  EXPECT_EQ(values(out.frames[1], "velocity"),
            (std::vector<std::string>{"2.5", "-2.5", "nan", "nan", "0.5", "-0.5"}));
}

TEST(H5md, CompressionOptionAddsShuffleAndDeflateAndKeepsEveryBit) {
  ASSERT_TRUE(python_module("h5py", "python3-h5py"));
  TempDir dir;
  OutputSpec spec;
  spec.format = "h5md";
  spec.every = 10;
  spec.columns = {"id", "species", "position", "velocity"};
  spec.options["compression"] = "4";
  spec.options["file"] = "\"packed.h5\"";
  std::vector<std::unique_ptr<Observer<2>>> writers;
  writers.push_back(make_trajectory_writer<2>(spec, dir.str()));
  const RunResult<2> run = run_with(small_system_2d(), std::move(writers), 10, 20);
  const ReaderOutput out = read_h5py(dir.file("packed.h5"));
  EXPECT_EQ(values(out.header, "compression:position"), std::vector<std::string>{"gzip"});
  EXPECT_EQ(values(out.header, "shuffle:position"), std::vector<std::string>{"1"});
  EXPECT_EQ(values(out.header, "compression:edges"), std::vector<std::string>{"none"});
  ASSERT_EQ(out.frames.size(), run.snapshots.size());
  for (std::size_t k = 0; k < out.frames.size(); ++k)
    expect_near_all(doubles(values(out.frames[k], "position")),
                    by_id(run.snapshots[k], &ParticleRecord<2>::x, 2), 0.0, "position");

  for (const char* bad : {"10", "-1", "true", "\"fast\""}) {
    spec.options["compression"] = bad;
    EXPECT_THROW((void)trajectory_file(spec), InputError) << bad;
  }
}

// No clock in the file (HDF5's object modification times are switched off): the same run gives
// the same bytes, as every other output of a deterministic run.
TEST(H5md, TheSameRunGivesTheSameBytes) {
  TempDir dir;
  (void)write_run(small_system_2d(), dir.file("a.h5"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // times have 1 s resolution
  (void)write_run(small_system_2d(), dir.file("b.h5"));
  const std::string a = read_text(dir.file("a.h5")), b = read_text(dir.file("b.h5"));
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "two runs of the same system wrote different H5MD files";
}

// A stage of zero steps shows the observers the same step twice: the frame is rewritten, not
// added, and holds the later state.
TEST(H5md, TheSameStepTwiceIsOneFrameWithTheLaterState) {
  ASSERT_TRUE(python_module("h5py", "python3-h5py"));
  TempDir dir;
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{10.0, 10.0}}, {Boundary::kPeriodic, Boundary::kPeriodic}};
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}}, 2.5);
  s.particles.add({{1, 2}}, {{0, 0}}, 0, 1);
  s.particles.add({{3, 4}}, {{0, 0}}, 0, 2);
  StepInfo<2> info;
  const std::string path = dir.file("twice.h5");
  H5mdTrajectory<2> writer(5, path, {Q::kPosition}, 0);
  writer.observe(s, info);
  s.step = 5;
  writer.observe(s, info);
  s.particles.x[0][0] = 1.25;  // e.g. a thermostat at the start of the next stage
  writer.observe(s, info);
  writer.finish(s);
  const ReaderOutput out = read_h5py(path);
  EXPECT_EQ(values(out.header, "series:position"), (std::vector<std::string>{"2", "2", "2"}));
  ASSERT_EQ(out.frames.size(), 2u);
  EXPECT_EQ(values(out.frames[1], "position_step"), std::vector<std::string>{"5"});
  EXPECT_EQ(values(out.frames[1], "position"),
            (std::vector<std::string>{"1.25", "2.0", "3.0", "4.0"}));
  EXPECT_EQ(values(out.frames[1], "edges_step"), std::vector<std::string>{"5"});
}

}  // namespace
}  // namespace macromd
