// `--force` deletes only what macromd made, never a user's files: through the real binary, on a
// folder of user files, on `.`, on `..`, on a run directory holding the scenario, on a live
// run (held by its flock), and for sweeps on a folder without the sweep marker.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "support/run_macromd.hpp"

namespace {

namespace fs = std::filesystem;
using macromd::testing::Result;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr const char* kScenario = R"(
[simulation]
name = "small"
dimension = 2
seed = 3
timestep = 0.005

[[stage]]
name = "run"
steps = 200

[box]
hi = [20.0, 20.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
name = "blob"
species = "a"
shape = { type = "disc", center = [10.0, 10.0], radius = 6.0 }
lattice = { type = "hex", spacing = 1.1 }
temperature = 0.3

[[output.field]]
every = 100
cell_size = 5.0
)";

class ForceReplace : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("macromd_force_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = dir_ / "small.toml";
    std::ofstream(scenario_) << kScenario;
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_, scenario_;
};

// Runs macromd with `arguments` from the folder `cwd`.
Result run_in(const fs::path& cwd, const std::string& arguments) {
  const fs::path here = fs::current_path();
  fs::current_path(cwd);
  const Result r = macromd::testing::run_macromd(arguments);
  fs::current_path(here);
  return r;
}

void expect_refused(const Result& r, const std::string& why) {
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--force will not replace"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing was deleted"), std::string::npos) << r.output;
}

TEST_F(ForceReplace, FolderOfUserFilesIsRefusedAndKept) {
  const fs::path project = dir_ / "project";
  fs::create_directories(project / "data");
  std::ofstream(project / "notes.txt") << "my notes";
  std::ofstream(project / "data" / "results.csv") << "1,2,3";
  expect_refused(run_in(dir_, "run --quiet --force small.toml --out project"),
                 "no manifest.json written by macromd");
  EXPECT_EQ(read_file(project / "notes.txt"), "my notes");
  EXPECT_EQ(read_file(project / "data" / "results.csv"), "1,2,3");
}

TEST_F(ForceReplace, ForeignManifestIsNotOurs) {
  const fs::path other = dir_ / "other";
  fs::create_directories(other);
  std::ofstream(other / "manifest.json") << R"({"program": "something-else"})";
  std::ofstream(other / "keep.txt") << "x";
  expect_refused(run_in(dir_, "run --quiet --force small.toml --out other"),
                 "no manifest.json written by macromd");
  EXPECT_TRUE(fs::exists(other / "keep.txt"));
}

TEST_F(ForceReplace, CurrentDirectoryIsRefusedEvenWhenItIsARunOfOurs) {
  // `.` holding the scenario and user files.
  expect_refused(run_in(dir_, "run --quiet --force small.toml --out ."), "current directory");
  EXPECT_TRUE(fs::exists(scenario_));
  // `.` that is a run directory of ours: still refused, since it holds the current directory.
  ASSERT_EQ(run_in(dir_, "run --quiet small.toml --out run").status, 0);
  expect_refused(run_in(dir_ / "run", "run --quiet --force ../small.toml --out ."),
                 "current directory");
  EXPECT_TRUE(fs::exists(dir_ / "run" / "manifest.json"));
  expect_refused(run_in(dir_ / "run" / "fields", "run --quiet --force ../../small.toml --out .."),
                 "current directory");
  EXPECT_TRUE(fs::exists(dir_ / "run" / "thermo.csv"));
}

TEST_F(ForceReplace, ParentDirectoryIsRefused) {
  const fs::path sub = dir_ / "sub";
  fs::create_directories(sub);
  expect_refused(run_in(sub, "run --quiet --force ../small.toml --out .."), "current directory");
  EXPECT_TRUE(fs::exists(scenario_));
  EXPECT_TRUE(fs::exists(sub));
}

TEST_F(ForceReplace, RunDirectoryHoldingTheScenarioIsRefused) {
  ASSERT_EQ(run_in(dir_, "run --quiet small.toml --out run").status, 0);
  fs::copy_file(scenario_, dir_ / "run" / "mine.toml");
  expect_refused(run_in(dir_, "run --quiet --force run/mine.toml --out run"),
                 "which this run reads");
  EXPECT_TRUE(fs::exists(dir_ / "run" / "mine.toml"));
}

TEST_F(ForceReplace, RunOfOursIsReplacedAndLocked) {
  ASSERT_EQ(run_in(dir_, "run --quiet small.toml --out run").status, 0);
  std::ofstream(dir_ / "run" / "old-frame") << "from the first run";
  const Result r = run_in(dir_, "run --quiet --force small.toml --out run/");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "old-frame"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "macromd.lock"));
  EXPECT_NE(read_file(dir_ / "run" / "macromd.lock").find("pid "), std::string::npos);
  // Nothing of the replaced directory is left beside it.
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".run.replaced"), std::string::npos)
        << entry.path();
}

TEST_F(ForceReplace, LiveRunIsNeitherReplacedNorJoined) {
  // A run long enough to be caught writing (killed at the end of the test).
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    fs::current_path(dir_);
    setenv("OMP_NUM_THREADS", "1", 1);
    execl(MACROMD_BINARY, MACROMD_BINARY, "run", "--quiet", "small.toml", "--out", "live", "--set",
          "stage.run.steps=100000000", static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path live = dir_ / "live";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(live / "manifest.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(fs::exists(live / "manifest.json"));

  const Result forced = run_in(dir_, "run --quiet --force small.toml --out live");
  kill(pid, SIGKILL);
  int raw = 0;
  waitpid(pid, &raw, 0);
  expect_refused(forced, "a live run is writing it (pid " + std::to_string(pid));
  EXPECT_TRUE(fs::exists(live / "manifest.json"));
  EXPECT_TRUE(fs::exists(live / "scenario.resolved.toml"));

  // Once the writer is gone (killed, so its lock is released), --force may replace it.
  const Result after = run_in(dir_, "run --quiet --force small.toml --out live");
  EXPECT_EQ(after.status, 0) << after.output;
}

TEST_F(ForceReplace, SweepReplacesOnlyItsOwnDirectory) {
  const std::string sweep = "sweep --force small.toml --set-list simulation.seed=1,2 --out ";
  // A folder of user files, and a run directory (a run is not a sweep).
  fs::create_directories(dir_ / "mine");
  std::ofstream(dir_ / "mine" / "keep.txt") << "x";
  expect_refused(run_in(dir_, sweep + "mine"), "no sweep.json written by macromd");
  EXPECT_TRUE(fs::exists(dir_ / "mine" / "keep.txt"));
  ASSERT_EQ(run_in(dir_, "run --quiet small.toml --out run").status, 0);
  expect_refused(run_in(dir_, sweep + "run"), "sweep.json");
  EXPECT_TRUE(fs::exists(dir_ / "run" / "manifest.json"));

  // A sweep of ours carries its marker and may be replaced.
  ASSERT_EQ(run_in(dir_, sweep + "sw").status, 0);
  EXPECT_NE(read_file(dir_ / "sw" / "sweep.json").find("\"kind\": \"sweep\""), std::string::npos);
  std::ofstream(dir_ / "sw" / "stale") << "x";
  const Result again = run_in(dir_, sweep + "sw");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_FALSE(fs::exists(dir_ / "sw" / "stale"));
  // And a run refuses to replace a sweep.
  expect_refused(run_in(dir_, "run --quiet --force small.toml --out sw"), "manifest.json");
}

}  // namespace
