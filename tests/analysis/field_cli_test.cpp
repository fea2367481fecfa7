// Field, profile and probe outputs through the real binary: the files of a run, and every
// malformed field option in bad_fields/ refused with exit status 2 at its file:line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/field_test_systems.hpp"
#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

using macromd::testing::Result;
Result macromd(const std::string& arguments) { return macromd::testing::run_macromd(arguments); }

const char* kScenario = R"(
[simulation]
name = "warm"
dimension = 2
seed = 2

[[stage]]
steps = 40

[box]
hi = [24.0, 16.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[species]]
name = "b"
mass = 2.0

[[body]]
species = "a"
shape = { type = "rectangle", lo = [0, 0], hi = [12, 16] }
lattice = { type = "hex", spacing = 1.12 }
temperature = 0.5

[[body]]
species = "b"
shape = { type = "rectangle", lo = [13, 0], hi = [23, 16] }
lattice = { type = "hex", spacing = 1.12 }
velocity = [0.3, 0]

[[output.field]]
name = "maps"
every = 5
samples = 4
cell_size = [3, 2]
min_samples = 5
images = ["temperature", "speed", "fraction.b"]
arrows = true
size = [400, 300]

[[output.profile]]
name = "across"
every = 10
samples = 2
start = [0, 8]
end = [24, 8]
bins = 8
width = 4

[[output.probe]]
name = "two"
every = 10
points = [[6, 8], [18, 8]]
radius = 3
fields = ["number_density", "velocity"]
)";

TEST(FieldCli, RunWritesFieldsMapsProfilesAndProbes) {
  testing::TempDir dir;
  const std::string scenario = dir.file("warm.toml");
  std::ofstream(scenario) << kScenario;
  const std::string out = dir.file("run");
  const Result r = macromd("run " + scenario + " --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path fields = fs::path(out) / "fields";
  for (const char* step : {"000000020", "000000040"}) {
    EXPECT_TRUE(fs::exists(fields / "maps" / (std::string("window_") + step + ".csv")));
    EXPECT_TRUE(fs::exists(fields / "maps" / (std::string("window_") + step + ".vti")));
    for (const char* image : {"temperature_", "speed_", "fraction.b_"}) {
      const fs::path png = fields / "maps" / (std::string(image) + step + ".png");
      ASSERT_TRUE(fs::exists(png)) << png;
      std::ifstream in(png, std::ios::binary);
      char magic[8] = {};
      in.read(magic, 8);
      EXPECT_EQ(std::string(magic + 1, 3), "PNG");
    }
  }
  EXPECT_TRUE(fs::exists(fields / "maps.pvd"));
  const auto csv = testing::read_csv((fields / "maps" / "window_000000040.csv").string());
  EXPECT_EQ(csv.meta.at("cells"), "8 8");
  EXPECT_EQ(csv.meta.at("cell_size"), "3 2");
  // Right half: species b moving at 0.3 without heat; left half: warm species a at rest.
  const auto vx = csv.column("velocity_x"), fb = csv.column("fraction.b"), x = csv.column("x");
  const auto t = csv.column("temperature");
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    if (x[k] > 15 && x[k] < 22) {
      EXPECT_EQ(fb[k], 1.0);
      EXPECT_NEAR(vx[k], 0.3, 0.1);
    }
    if (x[k] < 9) {
      EXPECT_EQ(fb[k], 0.0);
      EXPECT_GT(t[k], 0.05);
    }
  }

  const auto profile =
      testing::read_csv((fs::path(out) / "profiles" / "across" / "window_000000020.csv").string());
  EXPECT_EQ(profile.rows.size(), 8u);
  EXPECT_EQ(profile.header[0], "distance");
  EXPECT_EQ(profile.meta.at("bins"), "8");

  const auto probe = testing::read_csv((fs::path(out) / "probes" / "two.csv").string());
  EXPECT_EQ(probe.rows.size(), 5u);  // one-snapshot windows at 0, 10, 20, 30, 40
  EXPECT_EQ(probe.header[0], "step");
  EXPECT_EQ(probe.column("step").back(), 40.0);
  EXPECT_NEAR(probe.column("p1.velocity_x").back(), 0.3, 0.1);
  EXPECT_FALSE(fs::exists(fs::path(out) / "probes" / "two.csv.part"));

  // The resolved scenario runs again and gives the same field files.
  const std::string again = dir.file("again");
  const Result r2 = macromd("run " + (fs::path(out) / "scenario.resolved.toml").string() +
                            " --quiet --out " + again);
  ASSERT_EQ(r2.status, 0) << r2.output;
  std::ifstream a(fields / "maps" / "window_000000040.csv"),
      b(fs::path(again) / "fields" / "maps" / "window_000000040.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

TEST(FieldCli, ThreeDimensionalRunWritesSlicedMapsAndChecksCleanly) {
  testing::TempDir dir;
  const std::string scenario = dir.file("cube.toml");
  std::ofstream(scenario) << R"(
[simulation]
name = "cube"
dimension = 3

[[stage]]
steps = 10

[box]
hi = [8, 8, 8]

[[species]]
name = "a"

[[body]]
species = "a"
shape = { type = "box", lo = [0, 0, 0], hi = [8, 8, 8] }
lattice = { type = "sc", spacing = 1.0 }
temperature = 0.2

[[output.field]]
every = 5
samples = 2
cell_size = 2
images = ["number_density", "speed"]
arrows = true
slice_axis = "y"
slice_position = 3.0
size = [256, 256]
)";
  const Result check = macromd("check " + scenario);
  EXPECT_EQ(check.status, 0) << check.output;
  const std::string out = dir.file("run");
  const Result r = macromd("run " + scenario + " --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path maps = fs::path(out) / "fields" / "fields";
  EXPECT_TRUE(fs::exists(maps / "number_density_000000010.png"));
  EXPECT_TRUE(fs::exists(maps / "speed_000000010.png"));
  const auto csv = testing::read_csv((maps / "window_000000010.csv").string());
  EXPECT_EQ(csv.rows.size(), 64u);
  EXPECT_EQ(csv.header[2], "z");
  // 512 lattice points, 8 per cell of 2 x 2 x 2 at the start; the average stays near 1.
  double mean = 0.0;
  for (const double n : csv.column("number_density")) mean += n / 64.0;
  EXPECT_NEAR(mean, 1.0, 1e-12);  // every particle is in exactly one cell
}

TEST(FieldCli, EveryBadFieldOptionExitsTwoAtItsPosition) {
  const fs::path bad = fs::path(MACROMD_TEST_DATA) / "bad_fields";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(bad)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string expected = first.substr(std::string("# expect: ").size());
    for (const char* command : {"check", "run"}) {
      testing::TempDir dir;
      const std::string out = std::string(command) == "run" ? " --out " + dir.file("run") : "";
      const Result r = macromd(std::string(command) + " " + entry.path().string() + out);
      EXPECT_EQ(r.status, 2) << entry.path() << "\n" << r.output;
      EXPECT_NE(r.output.find("error: " + entry.path().string() + ":" + expected),
                std::string::npos)
          << entry.path() << "\nexpected: " << expected << "\ngot: " << r.output;
      EXPECT_FALSE(fs::exists(dir.file("run")));
    }
  }
  EXPECT_GE(files, 12);
}

}  // namespace
}  // namespace macromd
