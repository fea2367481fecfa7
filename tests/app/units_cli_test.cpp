// `macromd units` and the SI outputs of a run with [units], through the real binary: the
// worked example of docs/units.md is what the program prints, the SI columns and manifest
// agree with the mapping, and inconsistent units stop every command with exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

using testing::read_text;

namespace fs = std::filesystem;
using testing::run_macromd;
using testing::run_macromd_in;

// The fenced block after the line `<!-- units-example: NAME -->` in docs/units.md.
std::string doc_block(const std::string& doc, const std::string& name) {
  const std::string marker = "<!-- units-example: " + name + " -->\n";
  const auto at = doc.find(marker);
  if (at == std::string::npos) return "(no block " + name + ")";
  const auto open = doc.find('\n', at + marker.size());  // end of the ``` line
  const auto close = doc.find("\n```", open);
  return doc.substr(open + 1, close - open);
}

TEST(UnitsCommand, HelpListsTheOptions) {
  const auto r = run_macromd("units --help");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("--sizes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--set"), std::string::npos) << r.output;
}

TEST(UnitsCommand, WorkedExampleOfTheDocsIsWhatTheProgramPrints) {
  const std::string doc = read_text(std::string(MACROMD_SOURCE_DIR) + "/docs/units.md");
  const std::string file = "tests/app/data/aluminium-slab.toml";
  EXPECT_EQ(doc_block(doc, "scenario"), read_text(std::string(MACROMD_SOURCE_DIR) + "/" + file));
  const auto r = run_macromd_in(MACROMD_SOURCE_DIR, "units " + file);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(doc_block(doc, "output"), r.output);
  // The numbers the worked example is about, against a hand calculation from the inputs:
  // sigma = 0.1 m / 448; m = 2700 sqrt3/2 (1.12 sigma)^3; v_T = 6420 / 9.46631.
  const double sigma = 0.1 / 448.0, spacing = 1.12 * sigma;
  const double mass = 2700.0 * std::sqrt(3.0) / 2.0 * spacing * spacing * spacing;
  const double v_t = 6420.0 / 9.46631, tau = sigma / v_t;
  EXPECT_NEAR(sigma, 223.2e-6, 0.05e-6);
  EXPECT_NEAR(mass, 36.54e-9, 0.005e-9);
  EXPECT_NEAR(mass * v_t * v_t, 16.8e-3, 0.05e-3);
  EXPECT_NEAR(tau, 329.1e-9, 0.05e-9);
  EXPECT_NEAR(1e-3 / (0.005 * tau), 607662.0, 1.0);
  for (const char* shown :
       {"sigma                223.2 µm", "mass           m                    36.54 µg",
        "epsilon              16.8 mJ", "tau = sigma/v_T      329.1 ns", "0.005 tau = 1.646 ns",
        "steps per ms    607662", "(speed 100 m/s)"})
    EXPECT_NE(r.output.find(shown), std::string::npos) << shown << "\n" << r.output;
}

TEST(UnitsCommand, SizesOfTheScalingTableAndAScenarioWithoutUnits) {
  const auto r = run_macromd_in(MACROMD_SOURCE_DIR,
                                "units tests/app/data/aluminium-slab.toml --sizes 25000,400000");
  ASSERT_EQ(r.status, 0) << r.output;
  // 400000 / 100290 particles: sides x sqrt(3.988) = 1.997; the paper's speed 0.14745 x 1.99711;
  // sigma 223.2 um / 1.997; the run's 40000 steps x 1.997.
  EXPECT_NE(
      r.output.find("400000     1.997       0.294473     111.8 µm     164.8 ns          79884"),
      std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("25000    0.4993"), std::string::npos) << r.output;
  testing::TempDir dir;
  std::string text =
      read_text(std::string(MACROMD_SOURCE_DIR) + "/tests/app/data/aluminium-slab.toml");
  text = text.substr(0, text.find("[units]"));
  std::ofstream(dir.file("plain.toml")) << text;
  const auto plain = run_macromd("units " + dir.file("plain.toml"));
  ASSERT_EQ(plain.status, 0) << plain.output;
  EXPECT_NE(plain.output.find("no [units] section"), std::string::npos) << plain.output;
  EXPECT_NE(plain.output.find("time step       0.005 tau\n"), std::string::npos) << plain.output;
}

TEST(UnitsCommand, EpsilonGoesAsTheSoundSpeedSquaredAndSigmaAsTheSize) {
  const std::string file = "tests/app/data/aluminium-slab.toml";
  const auto value = [](const std::string& out, const std::string& row) {
    std::smatch m;
    std::regex_search(out, m, std::regex(row + R"( +.+? {2,}([0-9.e+-]+) (\S+))"));
    return m.size() > 2 ? m[1].str() + " " + m[2].str() : std::string("?");
  };
  const auto base =
      run_macromd_in(MACROMD_SOURCE_DIR, "units " + file + " --set units.sound_speed=3210.0");
  ASSERT_EQ(base.status, 0) << base.output;
  EXPECT_EQ(value(base.output, "energy"), "4.201 mJ");  // a quarter of 16.80 mJ
  const auto bigger = run_macromd_in(MACROMD_SOURCE_DIR, "units " + file + " --set units.size=0.2");
  ASSERT_EQ(bigger.status, 0) << bigger.output;
  EXPECT_EQ(value(bigger.output, "length"), "446.4 µm");
  const auto direct = run_macromd_in(
      MACROMD_SOURCE_DIR,
      "units " + file +
          " --set 'units={sigma = 1e-3, epsilon = 2.0, mass = 8.0, thickness = 0.01}'");
  ASSERT_EQ(direct.status, 0) << direct.output;
  EXPECT_EQ(value(direct.output, "velocity"), "500 mm/s");  // sqrt(2 / 8) m/s
  EXPECT_EQ(value(direct.output, "time"), "2 ms");          // 1e-3 m / 0.5 m/s
  EXPECT_EQ(value(direct.output, "pressure"), "200 MPa");   // 2 J / (1e-6 m^2 x 0.01 m)
}

const char* kSmall = R"([simulation]
name = "si"
dimension = 2
timestep = 0.005

[[stage]]
steps = 40

[box]
hi = [20.0, 20.0]

[[species]]
name = "a"

[[body]]
name = "blob"
species = "a"
shape = { type = "rectangle", lo = [2.0, 2.0], hi = [12.0, 8.0] }
lattice = { type = "hex", spacing = 1.12 }
temperature = 0.1

[output]
thermo = 10

[[output.image]]
every = 40
size = [200, 160]
)";

TEST(UnitsRun, ThermoHasTimeSiAndTheManifestTheUnits) {
  testing::TempDir dir;
  std::ofstream(dir.file("si.toml")) << kSmall << R"(
[units]
sigma = 2e-4
epsilon = 0.02
mass = 4e-8
)";
  const auto r =
      run_macromd("run " + dir.file("si.toml") + " --out " + dir.file("run") + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const double tau = 2e-4 * std::sqrt(4e-8 / 0.02);
  std::ifstream thermo(dir.file("run/thermo.csv"));
  std::string header, line;
  std::getline(thermo, header);
  ASSERT_EQ(header.substr(header.rfind(',') + 1), "time_si") << header;
  int rows = 0;
  while (std::getline(thermo, line)) {
    const double time = std::stod(line.substr(line.find(',') + 1));
    const double time_si = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_NEAR(time_si, time * tau, 1e-15 * tau) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5);
  const auto manifest = nlohmann::json::parse(read_text(dir.file("run/manifest.json")));
  ASSERT_TRUE(manifest.contains("units")) << manifest.dump(2);
  EXPECT_DOUBLE_EQ(manifest["units"]["sigma_m"].get<double>(), 2e-4);
  EXPECT_NEAR(manifest["units"]["tau_s"].get<double>(), tau, 1e-15 * tau);
  EXPECT_DOUBLE_EQ(manifest["units"]["thickness_m"].get<double>(), 2e-4);  // default: sigma
  // The resolved scenario keeps [units], so a rerun of it is labelled the same.
  EXPECT_NE(read_text(dir.file("run/scenario.resolved.toml")).find("[units]\nsigma = 0.0002"),
            std::string::npos);

  // Without [units]: no SI column, no units record.
  std::ofstream(dir.file("plain.toml")) << kSmall;
  ASSERT_EQ(
      run_macromd("run " + dir.file("plain.toml") + " --out " + dir.file("plain") + " --quiet")
          .status,
      0);
  std::ifstream plain(dir.file("plain/thermo.csv"));
  std::getline(plain, header);
  EXPECT_EQ(header.find("time_si"), std::string::npos);
  EXPECT_FALSE(nlohmann::json::parse(read_text(dir.file("plain/manifest.json"))).contains("units"));
}

// Errors found once shapes are known, through every command: exit 2, positioned, nothing
// written.
TEST(UnitsRun, SizeInconsistentWithTheBodyStopsEveryCommand) {
  testing::TempDir dir;
  std::ofstream(dir.file("bad.toml")) << kSmall << R"(
[units]
body = "blob"
size = [0.1, 0.1]
density = 2700.0
sound_speed = 6420.0
)";
  for (const std::string command : {"units", "check", "run"}) {
    const auto r = run_macromd(command + " " + dir.file("bad.toml") +
                               (command == "run" ? " --out " + dir.file("never") : ""));
    EXPECT_EQ(r.status, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("bad.toml:31:1: units.size: inconsistent with body 'blob'"),
              std::string::npos)
        << command << "\n"
        << r.output;
  }
  EXPECT_FALSE(fs::exists(dir.file("never")));
}

}  // namespace
}  // namespace macromd
