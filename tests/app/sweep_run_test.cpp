// `macromd sweep` end to end with the field averager: three sizes of a small squeeze (the same
// slab made of ever smaller quasi-particles), and replicas with fixed and varying seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "macromd/io/field_csv_reader.hpp"
#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// A slab on a fixed floor pressed by a tool; the particle size is sigma and the lattice spacing
// 1.12 sigma, so the sweep below keeps the object and makes N grow as 1 / sigma^2.
constexpr const char* kSqueeze = R"(
[simulation]
name = "squeeze"
dimension = 2
seed = 4
timestep = 0.004

[[stage]]
steps = 300

[box]
hi = [30.0, 20.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "m"

[[body]]
name = "floor"
species = "m"
shape = { type = "rectangle", lo = [0.0, 0.0], hi = [30.0, 2.0] }
lattice = { type = "hex", spacing = 1.12 }
role = "fixed"

[[body]]
name = "slab"
species = "m"
shape = { type = "rectangle", lo = [5.0, 3.0], hi = [25.0, 10.0] }
lattice = { type = "hex", spacing = 1.12 }
temperature = 0.05

[[body]]
name = "tool"
species = "m"
shape = { type = "rectangle", lo = [10.0, 11.5], hi = [20.0, 13.5] }
lattice = { type = "hex", spacing = 1.12 }
role = "tool"
velocity = [0.0, -0.5]

[output]
thermo = 100

[[output.field]]
every = 20
samples = 5
cell_size = 3.0
)";

std::vector<std::vector<std::string>> csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(testing::read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::istringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

class SweepRun : public ::testing::Test {
 protected:
  void SetUp() override { std::ofstream(scenario_) << kSqueeze; }
  testing::TempDir dir_;
  std::string scenario_ = dir_.file("squeeze.toml");
};

TEST_F(SweepRun, ThreeSizesGiveAFiniteConvergenceTable) {
  const std::string out = dir_.file("sweep");
  const auto r = testing::run_macromd("sweep " + scenario_ + " --out " + out +
                                      " --set-list species.m.sigma=1.0,0.8,0.64"
                                      " --set-list body.floor.lattice.spacing=1.12,0.896,0.7168"
                                      " --set-list body.slab.lattice.spacing=1.12,0.896,0.7168"
                                      " --set-list body.tool.lattice.spacing=1.12,0.896,0.7168");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("sweep: run 3/3"), std::string::npos) << r.output;
  const auto rows = csv(out + "/convergence.csv");
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"from", "to", "x", "field", "cells", "l1", "l2", "linf"}));
  std::set<std::string> pairs;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 8u);
    pairs.insert(rows[k][0] + ">" + rows[k][1]);
    EXPECT_GT(std::stol(rows[k][4]), 0) << rows[k][3];
    for (int c = 5; c < 8; ++c) EXPECT_TRUE(std::isfinite(std::stod(rows[k][c]))) << rows[k][3];
  }
  EXPECT_EQ(pairs, (std::set<std::string>{"1.0 1.12 1.12 1.12>0.8 0.896 0.896 0.896",
                                          "0.8 0.896 0.896 0.896>0.64 0.7168 0.7168 0.7168"}));
  EXPECT_TRUE(fs::exists(out + "/convergence.png"));
  EXPECT_TRUE(fs::exists(out +
                         "/0_species.m.sigma=1.0_body.floor.lattice.spacing=1.12_body.slab."
                         "lattice.spacing=1.12_body.tool.lattice.spacing=1.12/manifest.json"));
}

TEST_F(SweepRun, ReplicaSpreadIsZeroForAFixedSeedAndNotForVaryingSeeds) {
  const std::string fixed = dir_.file("fixed"), varying = dir_.file("varying");
  const std::string common = "sweep " + scenario_ + " --set stage.0.steps=200" +
                             " --set-list body.tool.velocity=[0,-0.5],[0,-0.25] --replicas 2";
  const auto a = testing::run_macromd(common + " --out " + fixed + " --set simulation.seed=9");
  ASSERT_EQ(a.status, 0) << a.output;
  const auto b = testing::run_macromd(common + " --out " + varying);
  ASSERT_EQ(b.status, 0) << b.output;
  const auto last_std = [](const std::string& value_dir) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(value_dir + "/fields/std"))
      if (e.path().extension() == ".csv") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return read_field_csv(files.back());
  };
  const FieldData zero = last_std(fixed + "/0_body.tool.velocity=_0,-0.5_");
  const FieldData spread = last_std(varying + "/0_body.tool.velocity=_0,-0.5_");
  double max_zero = 0.0, max_spread = 0.0;
  for (std::size_t k = 0; k < zero.cell_count(); ++k) {
    if (!zero.valid(k)) continue;
    max_zero = std::max(max_zero, std::abs(zero.column("temperature")[k]));
  }
  for (std::size_t k = 0; k < spread.cell_count(); ++k) {
    if (!spread.valid(k)) continue;
    max_spread = std::max(max_spread, spread.column("temperature")[k]);
  }
  EXPECT_EQ(max_zero, 0.0);
  EXPECT_GT(max_spread, 0.0);
  EXPECT_TRUE(fs::exists(fixed + "/convergence.csv"));
  EXPECT_TRUE(fs::exists(fixed + "/0_body.tool.velocity=_0,-0.5_/fields/std/window_000000200.vti"));
  EXPECT_TRUE(
      fs::exists(fixed + "/0_body.tool.velocity=_0,-0.5_/fields/mean/window_000000200.vti"));
}

}  // namespace
}  // namespace macromd
