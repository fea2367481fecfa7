// Coordination, damage and fragments through a real run: a projectile hits a cold slab.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "macromd/io/extxyz.hpp"
#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

constexpr const char* kImpact = R"(
[simulation]
name = "impact"
dimension = 2
seed = 2

[[stage]]
steps = 400

[box]
hi = [40.0, 30.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
name = "slab"
species = "a"
shape = { type = "rectangle", lo = [5.0, 2.0], hi = [35.0, 12.0] }
lattice = { type = "hex", spacing = 1.12 }

[[body]]
name = "bullet"
species = "a"
shape = { type = "disc", center = [20.0, 16.0], radius = 2.0 }
lattice = { type = "hex", spacing = 1.12 }
velocity = [0.0, -4.0]

[output]
thermo = 100
fragments = true

[[output.trajectory]]
every = 400
columns = ["id", "species", "position", "coordination", "damage"]
)";

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

TEST(DamageRun, ProjectileDamagesTheSlabAndFragmentsAreLogged) {
  testing::TempDir dir;
  const std::string scenario = dir.file("impact.toml");
  std::ofstream(scenario) << kImpact;
  const auto r = testing::run_macromd("run " + scenario + " --quiet --out " + dir.file("run"));
  ASSERT_EQ(r.status, 0) << r.output;

  // thermo.csv: fragments and largest_fragment columns; two bodies apart at step 0.
  const auto rows = csv_rows(dir.file("run/thermo.csv"));
  ASSERT_GE(rows.size(), 3u);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(rows[0].begin(), rows[0].end(), name) -
                                    rows[0].begin());
  };
  ASSERT_LT(col("fragments"), rows[0].size());
  ASSERT_LT(col("largest_fragment"), rows[0].size());
  EXPECT_EQ(rows[1][col("fragments")], "2");
  const long n = std::stol(rows[1][col("n_particles")]);
  const long largest = std::stol(rows[1][col("largest_fragment")]);
  EXPECT_GT(largest, n / 2);  // the slab
  EXPECT_LT(largest, n);

  // The trajectory: at step 0 every particle is undamaged and inner slab particles have the
  // hex lattice's 6 contacts; after the impact some particles have lost contacts.
  const std::vector<XyzFrame> frames = read_extxyz(dir.file("run/trajectory.extxyz"));
  ASSERT_EQ(frames.size(), 2u);
  const XyzColumn* coordination = frames[0].find("coordination");
  const XyzColumn* damage0 = frames[0].find("damage");
  const XyzColumn* damage1 = frames[1].find("damage");
  ASSERT_TRUE(coordination && damage0 && damage1);
  EXPECT_EQ(*std::max_element(damage0->real.begin(), damage0->real.end()), 0.0);
  EXPECT_EQ(*std::max_element(coordination->real.begin(), coordination->real.end()), 6.0);
  const double max_damage = *std::max_element(damage1->real.begin(), damage1->real.end());
  EXPECT_GT(max_damage, 0.0);
  EXPECT_LE(max_damage, 1.0);
}

TEST(DamageRun, ContactDistanceBeyondHalfThePeriodicBoxIsRefusedAtItsKey) {
  testing::TempDir dir;
  const std::string scenario = dir.file("impact.toml");
  std::string text = kImpact;
  text.replace(text.find("fragments = true"), 16, "fragments = true\ncontact_distance = 25.0");
  std::ofstream(scenario) << text;
  const auto r = testing::run_macromd("run " + scenario + " --out " + dir.file("run"));
  EXPECT_EQ(r.status, 2) << r.output;
  const auto at = text.find("contact_distance");
  const auto line = std::count(text.begin(), text.begin() + static_cast<long>(at), '\n') + 1;
  EXPECT_NE(r.output.find(fmt::format("{}:{}:1: output.contact_distance", scenario, line)),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));
}

}  // namespace
}  // namespace macromd
