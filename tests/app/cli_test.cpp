// End-to-end tests of the `macromd` command line through the real binary: every subcommand,
// --set, --out, refusal to overwrite, exit statuses, and the resolved-scenario round trip.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "support/run_macromd.hpp"

namespace {

namespace fs = std::filesystem;

using macromd::testing::Result;
Result macromd(const std::string& arguments) { return macromd::testing::run_macromd(arguments); }

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("macromd_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = (dir_ / "small.toml").string();
    std::ofstream(scenario_) << R"(
[simulation]
name = "small"
dimension = 2
seed = 3
timestep = 0.005

[[stage]]
name = "run"
steps = 300

[box]
hi = [24.0, 24.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
name = "blob"
species = "a"
shape = { type = "disc", center = [12.0, 10.0], radius = 7.0 }
lattice = { type = "hex", spacing = 1.1 }
temperature = 0.3

[[body]]
name = "tool"
species = "a"
role = "tool"
velocity = [0.0, -0.2]
shape = { type = "rectangle", lo = [9.0, 19.0], hi = [15.0, 21.0] }
lattice = { type = "square", spacing = 1.1 }

[output]
thermo = 50
)";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string scenario_;
};

TEST_F(Cli, VersionAndHelpOfEveryCommand) {
  const Result version = macromd("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("macromd 0."), std::string::npos) << version.output;
  for (const char* command : {"", "run ", "check ", "init ", "demo "}) {
    const Result help = macromd(std::string(command) + "--help");
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_NE(help.output.find("Usage"), std::string::npos) << command << help.output;
  }
}

TEST_F(Cli, RunWritesACompleteRunDirectory) {
  const fs::path out = dir_ / "run1";
  const Result r = macromd("run " + scenario_ + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // Not a terminal: plain progress lines, ending with the whole run's rate.
  EXPECT_NE(r.output.find("step 300 / 300 (100.0%)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("atom-steps/s"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\033[K"), std::string::npos) << "terminal codes in a pipe";
  EXPECT_TRUE(fs::exists(out / "scenario.resolved.toml"));
  EXPECT_TRUE(fs::exists(out / "thermo.csv"));
  EXPECT_FALSE(fs::exists(out / "thermo.csv.part"));
  const std::string thermo = read_file(out / "thermo.csv");
  EXPECT_EQ(thermo.rfind("step,time,n_particles,temperature,kinetic_energy,potential_energy,"
                         "total_energy,pressure",
                         0),
            0u);
  // Steps 0, 50, ..., 300: seven rows after the header.
  EXPECT_EQ(std::count(thermo.begin(), thermo.end(), '\n'), 8);
  const auto manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  EXPECT_EQ(manifest["status"], "completed");
  EXPECT_EQ(manifest["exit_status"], 0);
  EXPECT_EQ(manifest["steps"], 300);
  EXPECT_EQ(manifest["seed"], 3);
  EXPECT_EQ(manifest["threads"], 1);
  EXPECT_GT(manifest["particles"].get<int>(), 100);
  EXPECT_GT(manifest["atom_steps_per_second"].get<double>(), 0.0);
  for (const char* key :
       {"version", "git_commit", "command_line", "host", "start_time", "end_time", "wall_seconds"})
    EXPECT_TRUE(manifest.contains(key)) << key;
  // Seconds per phase of the step, in the manifest and in the table printed at the end; their
  // sum is the engine's share of the wall time, which is no more than the whole run's.
  double phases = 0.0;
  for (const char* phase :
       {"integrate", "operations", "domain", "halo", "neighbor", "force", "observers"}) {
    ASSERT_TRUE(manifest["timings"].contains(phase)) << phase;
    const double seconds = manifest["timings"][phase].get<double>();
    EXPECT_GE(seconds, 0.0) << phase;
    phases += seconds;
    EXPECT_NE(r.output.find(fmt::format("\n  {:<12} ", phase)), std::string::npos) << r.output;
  }
  EXPECT_EQ(manifest["timings"].size(), 7u);
  EXPECT_GT(manifest["timings"]["force"].get<double>(), 0.0);
  EXPECT_LE(phases, manifest["wall_seconds"].get<double>() + 1.0);
}

TEST_F(Cli, QuietPrintsNothing) {
  const Result r = macromd("run --quiet " + scenario_ + " --out " + (dir_ / "q").string());
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, "");
}

TEST_F(Cli, ExistingRunDirectoryIsRefusedUnlessForced) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(macromd("run --quiet " + scenario_ + " --out " + out.string()).status, 0);
  std::ofstream(out / "marker") << "keep me";
  const Result again = macromd("run --quiet " + scenario_ + " --out " + out.string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.output.find("already exists"), std::string::npos) << again.output;
  EXPECT_TRUE(fs::exists(out / "marker"));
  const Result forced = macromd("run --quiet --force " + scenario_ + " --out " + out.string());
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_FALSE(fs::exists(out / "marker"));
}

TEST_F(Cli, ResolvedScenarioRunsAgainToByteIdenticalThermo) {
  const fs::path first = dir_ / "first", second = dir_ / "second";
  ASSERT_EQ(macromd("run --quiet " + scenario_ + " --out " + first.string()).status, 0);
  const Result r = macromd("run --quiet " + (first / "scenario.resolved.toml").string() +
                           " --out " + second.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read_file(first / "thermo.csv"), read_file(second / "thermo.csv"));
  EXPECT_EQ(read_file(first / "scenario.resolved.toml"),
            read_file(second / "scenario.resolved.toml"));
}

TEST_F(Cli, SetOverridesAKeyAndIsRecorded) {
  const fs::path out = dir_ / "set";
  const Result r = macromd("run --quiet " + scenario_ + " --out " + out.string() +
                           " --set body.tool.velocity=[0,-0.4] --set stage.run.steps=100");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string resolved = read_file(out / "scenario.resolved.toml");
  EXPECT_NE(resolved.find("velocity = [0.0, -0.4]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("steps = 100"), std::string::npos) << resolved;
  const auto manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  EXPECT_EQ(manifest["steps"], 100);
  EXPECT_NE(manifest["command_line"].get<std::string>().find("--set body.tool.velocity"),
            std::string::npos);
}

TEST_F(Cli, BadOverrideExitsTwoWithoutRunDirectory) {
  const fs::path out = dir_ / "never";
  const Result r =
      macromd("run " + scenario_ + " --out " + out.string() + " --set body.nosuch.velocity=[0,1]");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nosuch"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, InputErrorFoundWhileBuildingExitsTwoWithoutRunDirectory) {
  const fs::path out = dir_ / "never";
  // A disc that pokes out of the box: found only when the bodies are built.
  const Result r =
      macromd("run " + scenario_ + " --out " + out.string() + " --set body.blob.shape.radius=13");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("body 'blob' extends outside the box"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, TrajectoryOutputsOfTheScenarioAreWritten) {
  const fs::path out = dir_ / "traj";
  const Result r = macromd(
      "run --quiet " + scenario_ + " --out " + out.string() +
      " --set 'output.trajectory=[{format=\"extxyz\", every=100}, {format=\"vtu\", every=150}, "
      "{format=\"lammps-dump\", every=300, columns=[\"id\", \"species\", \"position\", "
      "\"force\"]}]'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string xyz = read_file(out / "trajectory.extxyz");
  EXPECT_EQ(std::count(xyz.begin(), xyz.end(), '\n') > 0, true);
  EXPECT_NE(xyz.find("Step=300"), std::string::npos);
  for (const char* file : {"trajectory.dump", "trajectory.pvd", "trajectory/frame_000000.vtu",
                           "trajectory/frame_000150.vtu", "trajectory/frame_000300.vtu"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_FALSE(fs::exists(out / "trajectory.extxyz.part"));
}

TEST_F(Cli, ImageOutputsOfTheScenarioAreRendered) {
  const fs::path out = dir_ / "images";
  const Result r = macromd("run --quiet " + scenario_ + " --out " + out.string() +
                           " --set 'output.image=[{every=150, color_by=\"speed\"}]'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* frame : {"frame_000000000.png", "frame_000000150.png", "frame_000000300.png"})
    EXPECT_GT(fs::file_size(out / "images" / frame), 1000u) << frame;
  const Result bad = macromd("run " + scenario_ + " --out " + (dir_ / "never").string() +
                             " --set 'output.image=[{every=10, colormap=\"rainbow\"}]'");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_FALSE(fs::exists(dir_ / "never"));
}

TEST_F(Cli, UnavailableOutputsAreRefusedBeforeAnythingIsWritten) {
  const fs::path out = dir_ / "never";
  const struct {
    const char* set;
    const char* message;
  } cases[] = {
      {"'output.trajectory=[{format=\"lammps-data\", every=10, columns=[\"force\"]}]'",
       "a lammps-data trajectory cannot hold column 'force'"},
      {"'output.trajectory=[{format=\"h5md\", every=10, compression=12}]'",
       "trajectory compression: expected an integer 0 ... 9, got 12"},
      {"'output.trajectory=[{format=\"vtu\", every=10, final=true}]'",
       "trajectory format 'vtu' has no option 'final'"},
  };
  for (const auto& [set, message] : cases) {
    const Result r =
        macromd("run " + scenario_ + " --out " + out.string() + " --set " + std::string(set));
    EXPECT_EQ(r.status, 2) << set << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(Cli, CheckReportsBodiesPairsMemoryAndTimePerStep) {
  const Result r = macromd("check " + scenario_);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* part : {"blob", "tool", "total", "pair table", "memory:", "time per step:",
                           "box: [0, 0] to [24, 24] (x periodic, y reflecting)"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
}

TEST_F(Cli, InitWritesTheInitialConfiguration) {
  const fs::path file = dir_ / "start.extxyz";
  const Result r = macromd("init " + scenario_ + " --out " + file.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(file);
  std::size_t n = 0;
  in >> n;
  EXPECT_GT(n, 100u);
  std::string comment;
  std::getline(in, comment);
  std::getline(in, comment);
  EXPECT_NE(comment.find("Properties=species:S:1:pos:R:3:velo:R:3:id:I:1:body:S:1"),
            std::string::npos)
      << comment;
  EXPECT_NE(comment.find("Lattice=\"24 0 0 0 24 0 0 0 1\""), std::string::npos) << comment;
  // Quoted once, by the writer (it once came out as Origin="\"0 0 0\"", which ASE reads as text).
  EXPECT_NE(comment.find(" Origin=\"0 0 0\" "), std::string::npos) << comment;
}

TEST_F(Cli, UnknownFileAndUnknownCommandExitTwo) {
  EXPECT_EQ(macromd("run /nonexistent/file.toml").status, 2);
  EXPECT_EQ(macromd("frobnicate").status, 2);
}

// Every malformed scenario of the parser and model-building tests, through the real binary:
// exit status 2, a `file:line` message, and no run directory.
TEST(BadInput, EveryMalformedScenarioExitsTwoWithoutRunDirectory) {
  const fs::path out = fs::temp_directory_path() / "macromd_cli_bad_input_run";
  fs::remove_all(out);
  std::size_t files = 0;
  for (const char* folder : {"tests/scenario/bad", "tests/engine/bad_scenarios"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(MACROMD_SOURCE_DIR) / folder)) {
      if (entry.path().extension() != ".toml") continue;
      ++files;
      const Result r = macromd("run " + entry.path().string() + " --out " + out.string());
      EXPECT_EQ(r.status, 2) << entry.path() << "\n" << r.output;
      EXPECT_EQ(r.output.rfind("error: ", 0), 0u) << entry.path() << "\n" << r.output;
      // Positioned in the scenario or, for a broken imported file, in that file.
      EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(\.(toml|data|extxyz):[0-9]+)")))
          << entry.path() << "\n"
          << r.output;
      EXPECT_FALSE(fs::exists(out)) << entry.path() << " left a run directory";
      fs::remove_all(out);
    }
  }
  EXPECT_GE(files, 40u);
}

TEST(Examples, EveryExampleChecksCleanly) {
  std::size_t examples = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(MACROMD_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".toml") continue;
    ++examples;
    const Result r = macromd("check " + entry.path().string());
    EXPECT_EQ(r.status, 0) << entry.path() << "\n" << r.output;
  }
  EXPECT_GE(examples, 1u);
}

}  // namespace
