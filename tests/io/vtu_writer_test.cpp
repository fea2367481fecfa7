// The VTU trajectory writer: one .vtu per frame read back by VTK (Debian python3-vtk9 9.1,
// vtkXMLUnstructuredGridReader, through traj_vtk_read.py) with the same points and arrays, and
// the .pvd collection, parsed as XML, listing every frame with its time.
#include "macromd/io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include "io/trajectory_test_support.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;
using Q = TrajectoryQuantity;

const std::vector<Q> kAllColumns = {
    Q::kId,    Q::kSpecies,       Q::kGroup,           Q::kPosition, Q::kVelocity,
    Q::kForce, Q::kKineticEnergy, Q::kPotentialEnergy, Q::kSpeed,    Q::kVirial};

template <int D>
[[nodiscard]] RunResult<D> write_run(System<D> system, const TempDir& dir) {
  std::vector<std::unique_ptr<Observer<D>>> writers;
  writers.push_back(std::make_unique<VtuTrajectory<D>>(
      10, dir.file("trajectory.pvd"), dir.file("trajectory"), "trajectory", kAllColumns));
  return run_with(std::move(system), std::move(writers), 10, 40);
}

// A point-data or field array as VTK read it: type, components, values.
struct VtkArray {
  std::string type;
  int components = 0;
  std::vector<double> values;
};

[[nodiscard]] VtkArray vtk_array(const Block& b, const std::string& key) {
  const std::vector<std::string>& w = values(b, key);
  if (w.size() < 2) return {};
  return {w[0], std::stoi(w[1]), doubles({w.begin() + 2, w.end()})};
}

[[nodiscard]] std::string url_quoted(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == ' ' ? std::string("%20") : std::string(1, c);
  return out;
}

// What VTK read from each file, in order (one python start for all of them).
[[nodiscard]] std::vector<Block> vtk_read(const std::vector<std::string>& paths) {
  std::string args;
  for (const std::string& p : paths) args += fmt::format(" '{}'", p);
  const Command c = run_script("traj_vtk_read.py", args);
  EXPECT_EQ(c.status, 0) << c.output;
  std::vector<Block> frames =
      parse_reader_output(c.output, {"point", "field", "strings", "component"}).frames;
  EXPECT_EQ(frames.size(), paths.size()) << c.output;
  frames.resize(paths.size());
  return frames;
}

template <int D>
void expect_vtk_frame(const Block& b, const Snapshot<D>& s, const std::vector<std::string>& species,
                      const std::vector<std::string>& groups) {
  const std::size_t n = s.particles.size();
  const std::vector<std::string>& points = values(b, "points");
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points[0], std::to_string(n));
  expect_near_all(doubles({points.begin() + 1, points.end()}), by_id(s, &ParticleRecord<D>::x),
                  1e-12, "points");
  EXPECT_EQ(values(b, "points_type"), std::vector<std::string>{"double"});
  std::vector<std::string> cells = {std::to_string(n)};
  cells.resize(n + 1, "1");  // VTK_VERTEX
  EXPECT_EQ(values(b, "cells"), cells);

  const VtkArray id = vtk_array(b, "point:id");
  EXPECT_EQ(id.type, "long_long");
  std::vector<double> expected_ids;
  for (const std::int64_t i : ids(s)) expected_ids.push_back(static_cast<double>(i));
  EXPECT_EQ(id.values, expected_ids);
  std::vector<double> species_index, group_index, ke, pe, speed, virial;
  for (const auto& [i, r] : s.particles) {
    species_index.push_back(r.species);
    group_index.push_back(r.group);
    double v2 = 0.0;
    for (int d = 0; d < D; ++d) v2 += r.v[d] * r.v[d];
    ke.push_back(0.5 * r.mass * v2);
    speed.push_back(std::sqrt(v2));
    pe.push_back(r.pe);
    if constexpr (D == 2) {
      virial.insert(virial.end(), r.virial.begin(), r.virial.end());
    } else {  // VTK's order xx yy zz xy yz xz
      const auto& w = r.virial;
      virial.insert(virial.end(), {w[0], w[1], w[2], w[3], w[5], w[4]});
    }
  }
  const VtkArray sp = vtk_array(b, "point:species");
  EXPECT_EQ(sp.type, "int");
  EXPECT_EQ(sp.values, species_index);
  EXPECT_EQ(vtk_array(b, "point:group").values, group_index);
  const VtkArray velocity = vtk_array(b, "point:velocity");
  EXPECT_EQ(velocity.components, 3);
  expect_near_all(velocity.values, by_id(s, &ParticleRecord<D>::v), 1e-12, "velocity");
  const VtkArray force = vtk_array(b, "point:force");
  EXPECT_EQ(force.components, 3);
  EXPECT_EQ(force.type, "double");
  expect_near_all(force.values, by_id(s, &ParticleRecord<D>::f), 1e-12, "force");
  expect_near_all(vtk_array(b, "point:kinetic_energy").values, ke, 1e-14, "kinetic_energy");
  expect_near_all(vtk_array(b, "point:speed").values, speed, 1e-14, "speed");
  EXPECT_EQ(vtk_array(b, "point:potential_energy").values, pe);
  const VtkArray vir = vtk_array(b, "point:virial");
  EXPECT_EQ(vir.components, kSymComponents<D>);
  EXPECT_EQ(vir.values, virial);
  // "component virial <k> <name>" lines, all under "component:virial".
  const std::vector<std::string> component_names =
      D == 2 ? std::vector<std::string>{"0", "xx", "1", "yy", "2", "xy"}
             : std::vector<std::string>{"0", "xx", "1", "yy", "2", "zz",
                                        "3", "xy", "4", "yz", "5", "xz"};
  EXPECT_EQ(values(b, "component:virial"), component_names);

  EXPECT_EQ(vtk_array(b, "field:TimeValue").values, std::vector<double>{s.time});
  EXPECT_EQ(vtk_array(b, "field:step").values, std::vector<double>{static_cast<double>(s.step)});
  std::vector<std::string> quoted_species, quoted_groups;
  for (const auto& x : species) quoted_species.push_back(url_quoted(x));
  for (const auto& x : groups) quoted_groups.push_back(url_quoted(x));
  EXPECT_EQ(values(b, "strings:species_names"), quoted_species);
  EXPECT_EQ(values(b, "strings:group_names"), quoted_groups);
}

// The collection lists every frame in order with its time, and VTK reads each listed file.
template <int D>
void expect_pvd_lists(const TempDir& dir, const std::vector<Snapshot<D>>& snapshots) {
  ASSERT_TRUE(python_module("vtk", "python3-vtk9"));
  const Command c =
      run_script("traj_vtk_read.py", fmt::format("--pvd '{}'", dir.file("trajectory.pvd")));
  ASSERT_EQ(c.status, 0) << c.output;
  const ReaderOutput out = parse_reader_output(c.output, {});
  EXPECT_EQ(values(out.header, "datasets"),
            std::vector<std::string>{std::to_string(snapshots.size())});
  ASSERT_EQ(out.frames.size(), snapshots.size()) << c.output;
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    SCOPED_TRACE(fmt::format("dataset {}", k));
    const Block& b = out.frames[k];
    EXPECT_EQ(std::stod(values(b, "timestep").at(0)), snapshots[k].time);
    EXPECT_EQ(values(b, "file"), std::vector<std::string>{fmt::format("trajectory/frame_{:06d}.vtu",
                                                                      snapshots[k].step)});
    EXPECT_EQ(std::stod(values(b, "time_value").at(0)), snapshots[k].time);
    EXPECT_EQ(values(b, "npoints"),
              std::vector<std::string>{std::to_string(snapshots[k].particles.size())});
  }
}

template <int D>
void expect_vtk_reads_every_frame(const TempDir& dir, const RunResult<D>& run,
                                  const std::vector<std::string>& species,
                                  const std::vector<std::string>& groups) {
  ASSERT_TRUE(python_module("vtk", "python3-vtk9"));
  std::vector<std::string> paths;
  for (const Snapshot<D>& s : run.snapshots) {
    paths.push_back(dir.file(fmt::format("trajectory/frame_{:06d}.vtu", s.step)));
    EXPECT_FALSE(fs::exists(paths.back() + ".tmp"));
  }
  const std::vector<Block> frames = vtk_read(paths);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    SCOPED_TRACE(fmt::format("step {}", run.snapshots[k].step));
    expect_vtk_frame(frames[k], run.snapshots[k], species, groups);
  }
}

TEST(VtuWriter, VtkReadsEvery2DFrameWithPointsArraysAndNames) {
  TempDir dir;
  const RunResult<2> run = write_run(small_system_2d(), dir);
  expect_resorted(run);
  expect_vtk_reads_every_frame(dir, run, {"metal", "wall"}, {"all", "slab top"});
  expect_pvd_lists(dir, run.snapshots);
}

TEST(VtuWriter, VtkReadsEvery3DFrameWithTensorOrderedVirial) {
  TempDir dir;
  const RunResult<3> run = write_run(small_system_3d(), dir);
  expect_resorted(run);
  expect_vtk_reads_every_frame(dir, run, {"Ar", "Cu"}, {"all"});
  expect_pvd_lists(dir, run.snapshots);
}

TEST(VtuWriter, PvdIsRewrittenAfterEachFrameSoAnUnfinishedRunHasASeries) {
  ASSERT_TRUE(python_module("vtk", "python3-vtk9"));
  TempDir dir;
  System<2> s = small_system_2d();
  ForceField<2> forces = testing::lj_forces(s);
  std::vector<Snapshot<2>> snapshots;
  Simulation<2> sim(std::move(s), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<Recorder<2>>(5, &snapshots));
  sim.add_observer(std::make_unique<VtuTrajectory<2>>(5, dir.file("trajectory.pvd"),
                                                      dir.file("trajectory"), "trajectory",
                                                      std::vector<Q>{Q::kId, Q::kPosition}));
  sim.setup();
  sim.run(10);  // no finish(): the run "crashed" here
  ASSERT_EQ(snapshots.size(), 3u);
  expect_pvd_lists(dir, snapshots);
  EXPECT_FALSE(fs::exists(dir.file("trajectory.pvd.tmp")));
}

TEST(VtuWriter, FieldDataHoldsBoxAndPeriodicAxes) {
  ASSERT_TRUE(python_module("vtk", "python3-vtk9"));
  TempDir dir;
  VtuTrajectory<2> writer(1, dir.file("t.pvd"), dir.file("t"), "t", {Q::kId});
  System<2> s = small_system_2d();
  s.particles.resize_owned_columns();
  s.step = 1234567;
  writer.observe(s, StepInfo<2>{});
  writer.finish(s);
  EXPECT_EQ(vtu_frame_name(1234567), "frame_1234567.vtu");
  const Block b = vtk_read({dir.file("t/frame_1234567.vtu")}).front();
  EXPECT_EQ(vtk_array(b, "field:box_lo").values, (std::vector<double>{-2, 1, 0}));
  EXPECT_EQ(vtk_array(b, "field:box_hi").values, (std::vector<double>{8, 9, 0}));
  EXPECT_EQ(vtk_array(b, "field:periodic").values, (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(writer.frames().size(), 1u);
  EXPECT_NE(read_text(dir.file("t.pvd")).find("file=\"t/frame_1234567.vtu\""), std::string::npos);
}

}  // namespace
}  // namespace macromd
