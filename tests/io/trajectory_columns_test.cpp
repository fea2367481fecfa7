// The trajectory column model (names -> quantities, a frame gathered in id order with derived
// quantities) and the factory that turns an [[output.trajectory]] spec into a writer.
#include "macromd/io/trajectory_columns.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/trajectory_test_support.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/extxyz_trajectory.hpp"
#include "macromd/io/h5md_trajectory.hpp"
#include "macromd/io/lammps_data_trajectory.hpp"
#include "macromd/io/lammps_dump.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/io/vtu_writer.hpp"

namespace macromd {
namespace {

using namespace trajectory_test;

[[nodiscard]] Origin origin_with_keys() {
  Origin o;
  o.table = {"scenario.toml", 30, 1};
  o.keys["format"] = {"scenario.toml", 31, 10};
  o.keys["columns"] = {"scenario.toml", 33, 11};
  o.keys["every"] = {"scenario.toml", 32, 9};
  o.keys["file"] = {"scenario.toml", 34, 8};
  o.keys["precision"] = {"scenario.toml", 35, 13};
  return o;
}

void expect_at(const InputError& e, int line, int column) {
  EXPECT_EQ(e.where().file, "scenario.toml");
  EXPECT_EQ(e.where().line, line);
  EXPECT_EQ(e.where().column, column);
}

TEST(TrajectoryColumns, ParsesEveryScenarioColumnInOrder) {
  const std::vector<TrajectoryQuantity> q =
      parse_trajectory_columns({"virial", "id", "species", "group", "position", "velocity", "force",
                                "kinetic_energy", "potential_energy", "speed"},
                               origin_with_keys());
  ASSERT_EQ(q.size(), 10u);
  EXPECT_EQ(q[0], TrajectoryQuantity::kVirial);
  EXPECT_EQ(q[1], TrajectoryQuantity::kId);
  EXPECT_EQ(q[9], TrajectoryQuantity::kSpeed);
  for (const TrajectoryQuantity x : q)
    EXPECT_EQ(parse_trajectory_columns({std::string(column_name(x))}, {})[0], x);
  EXPECT_EQ(column_width<2>(TrajectoryQuantity::kVirial), 3);
  EXPECT_EQ(column_width<3>(TrajectoryQuantity::kVirial), 6);
  EXPECT_EQ(column_width<2>(TrajectoryQuantity::kForce), 2);
  EXPECT_EQ(column_width<3>(TrajectoryQuantity::kSpeed), 1);
}

TEST(TrajectoryColumns, CoordinationAndDamageComeFromTheDamageTrackerInIdOrder) {
  using Q = TrajectoryQuantity;
  const std::vector<Q> q = parse_trajectory_columns({"id", "coordination", "damage"}, {});
  ASSERT_EQ(q, (std::vector<Q>{Q::kId, Q::kCoordination, Q::kDamage}));
  EXPECT_TRUE(needs_contacts(q));
  EXPECT_FALSE(needs_state(q));
  // Ids 30, 10, 20 stored in that order; 10 and 20 are 1 sigma apart, 30 is far from both.
  System<2> s;
  s.box.hi = {10.0, 10.0};
  s.box.boundary = {Boundary::kReflecting, Boundary::kReflecting};
  s.pairs = PairTable({Species{"a"}});
  s.particles.add({{8.0, 8.0}}, {{0, 0}}, 0, 30);
  s.particles.add({{1.0, 1.0}}, {{0, 0}}, 0, 10);
  s.particles.add({{2.0, 1.0}}, {{0, 0}}, 0, 20);
  StepInfo<2> info;
  EXPECT_THROW((void)gather_frame(s, info, q), std::logic_error);  // not tracked
  DamageTracker<2> tracker;
  tracker.update(s);
  s.particles.x[0][2] = 4.0;  // id 20 moves away from id 10: both lose their only contact
  s.step = 10;
  tracker.update(s);
  info.damage = &tracker;
  const TrajectoryFrame<2> f = gather_frame(s, info, q);
  EXPECT_EQ(f.find(Q::kCoordination)->real, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(f.find(Q::kDamage)->real, (std::vector<double>{1, 1, 0}));
}

TEST(TrajectoryColumns, UnknownAndRepeatedColumnsAreInputErrors) {
  try {
    (void)parse_trajectory_columns({"id", "temperature"}, origin_with_keys());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'temperature'"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("kinetic_energy"), std::string::npos) << e.hint();
    expect_at(e, 33, 11);
  }
  EXPECT_THROW((void)parse_trajectory_columns({"id", "force", "id"}, origin_with_keys()),
               InputError);
}

TEST(TrajectoryColumns, OnlyVelocityEnergyAndVirialColumnsNeedATalliedStep) {
  using Q = TrajectoryQuantity;
  EXPECT_FALSE(
      needs_state(std::vector<Q>{Q::kId, Q::kSpecies, Q::kGroup, Q::kPosition, Q::kForce}));
  for (const Q q : {Q::kVelocity, Q::kKineticEnergy, Q::kPotentialEnergy, Q::kSpeed, Q::kVirial})
    EXPECT_TRUE(needs_state(std::vector<Q>{Q::kId, q})) << column_name(q);
}

TEST(TrajectoryColumns, GatheredFrameIsSortedByIdWithDerivedQuantities) {
  System<2> s;
  s.box = {{{0.0, 0.0}}, {{10.0, 10.0}}, {Boundary::kPeriodic, Boundary::kOpen}};
  s.pairs = PairTable({Species{"light", 1.0, 1.0, 1.0}, Species{"heavy", 4.0, 1.0, 1.0}}, 2.5);
  s.groups = {Group<2>{}, Group<2>{}};
  s.groups[1].name = "tool";
  // Stored in the order 30, 10, 20: the frame must list 10, 20, 30.
  s.particles.add({{3.0, 3.5}}, {{0, 0}}, 1, 30, 1);
  s.particles.add({{1.0, 1.5}}, {{0, 0}}, 0, 10, 0);
  s.particles.add({{2.0, 2.5}}, {{0, 0}}, 1, 20, 0);
  auto& p = s.particles;
  for (std::size_t i = 0; i < 3; ++i) {
    p.f[0][i] = 10.0 * static_cast<double>(i) + 1.0;
    p.f[1][i] = -p.f[0][i];
    p.pe[i] = -1.5 - static_cast<double>(i);
    for (int k = 0; k < 3; ++k) p.virial[k][i] = 100.0 * static_cast<double>(i) + k;
  }
  s.step = 120;
  s.time = 0.6;
  // Whole-step velocities (3, 4) -> speed 5; differ from the half-step ones in p.v.
  std::array<std::vector<double>, 2> v = {std::vector<double>{3.0, 0.3, -1.0},
                                          std::vector<double>{4.0, 0.4, 0.0}};
  StepInfo<2> info;
  info.velocity = &v;
  using Q = TrajectoryQuantity;
  const std::vector<Q> q = {Q::kId,     Q::kSpecies,       Q::kGroup,           Q::kPosition,
                            Q::kForce,  Q::kKineticEnergy, Q::kPotentialEnergy, Q::kSpeed,
                            Q::kVirial, Q::kVelocity};
  const TrajectoryFrame<2> f = gather_frame(s, info, q);
  EXPECT_EQ(f.step, 120);
  EXPECT_EQ(f.time, 0.6);
  EXPECT_EQ(f.n, 3u);
  EXPECT_EQ(f.species_names, (std::vector<std::string>{"light", "heavy"}));
  EXPECT_EQ(f.species_masses, (std::vector<double>{1.0, 4.0}));
  EXPECT_EQ(f.group_names, (std::vector<std::string>{"all", "tool"}));
  ASSERT_EQ(f.columns.size(), q.size());
  EXPECT_EQ(f.find(Q::kId)->integer, (std::vector<std::int64_t>{10, 20, 30}));
  EXPECT_EQ(f.find(Q::kSpecies)->integer, (std::vector<std::int64_t>{0, 1, 1}));
  EXPECT_EQ(f.find(Q::kGroup)->integer, (std::vector<std::int64_t>{0, 0, 1}));
  EXPECT_EQ(f.find(Q::kPosition)->real, (std::vector<double>{1.0, 1.5, 2.0, 2.5, 3.0, 3.5}));
  EXPECT_EQ(f.find(Q::kForce)->real, (std::vector<double>{11, -11, 21, -21, 1, -1}));
  EXPECT_EQ(f.find(Q::kVelocity)->real, (std::vector<double>{0.3, 0.4, -1.0, 0.0, 3.0, 4.0}));
  // 1/2 m v^2: id 10 (m 1, v 0.5), id 20 (m 4, v 1), id 30 (m 4, v 5).
  const std::vector<double>& ke = f.find(Q::kKineticEnergy)->real;
  ASSERT_EQ(ke.size(), 3u);
  EXPECT_DOUBLE_EQ(ke[0], 0.5 * 1.0 * 0.25);
  EXPECT_DOUBLE_EQ(ke[1], 0.5 * 4.0 * 1.0);
  EXPECT_DOUBLE_EQ(ke[2], 0.5 * 4.0 * 25.0);
  const std::vector<double>& speed = f.find(Q::kSpeed)->real;
  EXPECT_DOUBLE_EQ(speed[0], 0.5);
  EXPECT_DOUBLE_EQ(speed[1], 1.0);
  EXPECT_DOUBLE_EQ(speed[2], 5.0);
  EXPECT_EQ(f.find(Q::kPotentialEnergy)->real, (std::vector<double>{-2.5, -3.5, -1.5}));
  EXPECT_EQ(f.find(Q::kVirial)->width, 3);
  EXPECT_EQ(f.find(Q::kVirial)->real, (std::vector<double>{100, 101, 102, 200, 201, 202, 0, 1, 2}));

  // Without a state column the velocities are not read at all (the engine leaves them unset).
  StepInfo<2> untallied;
  const TrajectoryFrame<2> g = gather_frame(s, untallied, std::vector<Q>{Q::kId, Q::kPosition});
  EXPECT_EQ(g.find(Q::kId)->integer, (std::vector<std::int64_t>{10, 20, 30}));
}

// ---- Factory ----

[[nodiscard]] OutputSpec spec(const std::string& format,
                              std::vector<std::string> columns = {"id", "species", "position"}) {
  OutputSpec s;
  s.format = format;
  s.every = 10;
  s.columns = std::move(columns);
  s.origin = origin_with_keys();
  return s;
}

TEST(TrajectoryFactory, MakesTheWriterOfEachFormatWithItsDefaultFile) {
  TempDir dir;
  const auto extxyz = make_trajectory_writer<2>(spec("extxyz"), dir.str());
  const auto* x = dynamic_cast<const ExtxyzTrajectory<2>*>(extxyz.get());
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->path(), dir.file("trajectory.extxyz"));
  EXPECT_EQ(extxyz->interval(), 10);
  EXPECT_TRUE(fs::exists(dir.file("trajectory.extxyz.part")));

  const auto dump = make_trajectory_writer<3>(spec("lammps-dump"), dir.str());
  const auto* d = dynamic_cast<const LammpsDumpTrajectory<3>*>(dump.get());
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->path(), dir.file("trajectory.dump"));

  const auto vtu = make_trajectory_writer<3>(spec("vtu"), dir.str());
  const auto* v = dynamic_cast<const VtuTrajectory<3>*>(vtu.get());
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->pvd_path(), dir.file("trajectory.pvd"));
  EXPECT_TRUE(fs::is_directory(dir.file("trajectory")));

  const auto h5md = make_trajectory_writer<3>(spec("h5md"), dir.str());
  const auto* h = dynamic_cast<const H5mdTrajectory<3>*>(h5md.get());
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->path(), dir.file("trajectory.h5"));
  EXPECT_TRUE(fs::exists(dir.file("trajectory.h5.part")));

  const auto data = make_trajectory_writer<2>(spec("lammps-data"), dir.str());
  EXPECT_NE(dynamic_cast<const LammpsDataTrajectory<2>*>(data.get()), nullptr);
  EXPECT_TRUE(fs::is_directory(dir.file("lammps")));

  EXPECT_FALSE(extxyz->needs_state());  // id, species, position: no tally needed
  EXPECT_TRUE(make_trajectory_writer<2>(spec("vtu", {"velocity"}), dir.str())->needs_state());
}

TEST(TrajectoryFactory, FileOptionNamesTheFileAndItsSubfoldersAreCreated) {
  TempDir dir;
  OutputSpec s = spec("vtu");
  s.options["file"] = "\"series/run.pvd\"";
  EXPECT_EQ(trajectory_file(s), "series/run.pvd");
  const auto vtu = make_trajectory_writer<2>(s, dir.str());
  EXPECT_EQ(dynamic_cast<const VtuTrajectory<2>*>(vtu.get())->pvd_path(),
            dir.file("series/run.pvd"));
  EXPECT_TRUE(fs::is_directory(dir.file("series/run")));

  OutputSpec x = spec("extxyz");
  x.options["file"] = "'deep/er/traj.xyz'";  // a TOML literal string
  const auto writer = make_trajectory_writer<3>(x, dir.str());
  EXPECT_TRUE(fs::exists(dir.file("deep/er/traj.xyz.part")));
}

TEST(TrajectoryFactory, UnknownFormatIsRefusedAtTheFormatKey) {
  TempDir dir;
  try {
    (void)make_trajectory_writer<3>(spec("xyz"), dir.str());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "'xyz' is not a trajectory format");
    expect_at(e, 31, 10);
  }
  EXPECT_TRUE(fs::is_empty(dir.str())) << "a refused spec must not create files";
}

TEST(TrajectoryFactory, CoordinationColumnIsAccepted) {
  TempDir dir;
  EXPECT_NO_THROW(
      (void)make_trajectory_writer<2>(spec("lammps-dump", {"id", "coordination"}), dir.str()));
}

TEST(TrajectoryFactory, BadOptionsAreInputErrorsAtTheirKeys) {
  TempDir dir;
  const auto expect_error_at = [&](OutputSpec s, int line, int column) {
    try {
      (void)make_trajectory_writer<2>(s, dir.str());
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      expect_at(e, line, column);
    }
  };
  OutputSpec unknown = spec("extxyz");
  unknown.options["precision"] = "6";
  expect_error_at(unknown, 35, 13);
  for (const std::string bad : {"42", "\"\"", "\"/tmp/x.extxyz\"", "\"../x.extxyz\"",
                                "\"a/../../x\"", "\"folder/\"", "\"unterminated"}) {
    OutputSpec s = spec("extxyz");
    s.options["file"] = bad;
    SCOPED_TRACE(bad);
    expect_error_at(s, 34, 8);
  }
  OutputSpec not_pvd = spec("vtu");
  not_pvd.options["file"] = "\"frames.vtu\"";
  expect_error_at(not_pvd, 34, 8);
  OutputSpec negative = spec("vtu");
  negative.every = -1;
  expect_error_at(negative, 32, 9);
  EXPECT_TRUE(fs::is_empty(dir.str()));
}

}  // namespace
}  // namespace macromd
