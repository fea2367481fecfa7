// Output specs that cannot be written and output directories that cannot be created, through
// the real binary. Each file in bad_outputs/ is a scenario that parses but whose outputs are
// refused before anything is written; its first line says where and what:
//   # expect: <line>:<column>: <part of the message>
// and `macromd run` must exit with 2, print `error: <file>:<line>:<column>: ...` and leave no
// run directory.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

using testing::Result;
Result macromd(const std::string& arguments) { return testing::run_macromd(arguments); }

const fs::path kBad = fs::path(MACROMD_TEST_DATA) / "bad_outputs";

std::vector<std::string> bad_files() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kBad))
    if (e.path().extension() == ".toml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class BadOutput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadOutput, RunExitsTwoAtThePositionWithoutRunDirectory) {
  const fs::path file = kBad / GetParam();
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  ASSERT_EQ(first.rfind(prefix, 0), 0u) << file << " lacks an expect line";
  const std::string expected = first.substr(prefix.size());
  testing::TempDir dir("macromd_bad_output");
  const fs::path out = dir.path() / "run";
  const Result r = macromd(fmt::format("run '{}' --out '{}'", file.string(), out.string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("error: " + file.string() + ":" + expected), std::string::npos)
      << "expected: " << expected << "\n     got: " << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused output left a run directory";
}

INSTANTIATE_TEST_SUITE_P(Files, BadOutput, ::testing::ValuesIn(bad_files()), [](const auto& info) {
  std::string name = info.param.substr(0, info.param.size() - 5);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

const std::string kScenario = fs::path(MACROMD_SOURCE_DIR) / "tests/scenario/minimal.toml";

// Root may write anywhere whatever the permissions; a regular file where a folder must be stops
// everyone. The run has not started, but it is not the scenario's fault: exit status 1.
TEST(OutputFailure, RunDirectoryThatCannotBeCreatedIsAClearErrorNamingIt) {
  testing::TempDir dir("macromd_output_failure");
  { std::ofstream(dir.path() / "a_file") << "x"; }
  const fs::path out = dir.path() / "a_file" / "run";
  const Result r = macromd(fmt::format("run '{}' --out '{}'", kScenario, out.string()));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("cannot create run directory '" + out.string() + "'"), std::string::npos)
      << r.output;
}

// H5MD and LAMMPS data outputs from a scenario, end to end: the files under their final names,
// nothing left as .part or .tmp.
TEST(OutputFailure, H5mdAndLammpsDataFromAScenarioAreCompleteAfterTheRun) {
  testing::TempDir dir("macromd_output_run");
  const fs::path scenario = dir.path() / "slab.toml";
  std::ofstream(scenario) << R"([simulation]
dimension = 2

[[stage]]
steps = 20

[box]
hi = [20.0, 12.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
species = "a"
shape = { type = "rectangle", lo = [0, 1], hi = [20, 8] }
lattice = { type = "hex", spacing = 1.12 }
temperature = 0.2
)";
  const fs::path out = dir.path() / "run";
  const Result r = macromd(fmt::format(
      "run --quiet '{}' --out '{}' --set 'output.trajectory=[{{format=\"h5md\", every=5, "
      "compression=1}}, {{format=\"lammps-data\", every=5, file=\"restart\", final=true}}]'",
      scenario.string(), out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GT(fs::file_size(out / "trajectory.h5"), 1000u);
  EXPECT_TRUE(fs::exists(out / "restart" / "final.data"));
  EXPECT_TRUE(fs::exists(out / "restart" / "in.settings"));
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_FALSE(name.ends_with(".part") || name.ends_with(".tmp")) << e.path();
  }
  std::ifstream resolved(out / "scenario.resolved.toml");
  std::string text((std::istreambuf_iterator<char>(resolved)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("compression = 1"), std::string::npos) << text;
  EXPECT_NE(text.find("final = true"), std::string::npos) << text;
}

// A run killed (SIGKILL: no chance to clean up) while writing H5MD leaves no trajectory.h5, only
// trajectory.h5.part.
TEST(OutputFailure, KilledRunLeavesNoH5mdFileUnderItsFinalName) {
  testing::TempDir dir("macromd_output_kill");
  const fs::path scenario = dir.path() / "cube.toml";
  std::ofstream(scenario) << R"([simulation]
dimension = 3

[[stage]]
steps = 100000000

[box]
hi = [8.96, 8.96, 8.0]
boundary = ["periodic", "periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
species = "a"
shape = { type = "box", lo = [0, 0, 1], hi = [8.96, 8.96, 6] }
lattice = { type = "sc", spacing = 1.12 }
temperature = 0.2

[[output.trajectory]]
format = "h5md"
every = 50
)";
  const fs::path out = dir.path() / "run";
  const fs::path part = out / "trajectory.h5.part";
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl(MACROMD_BINARY, MACROMD_BINARY, "run", "--quiet", scenario.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  // A few frames (~10 kB each after a header of a few kB), or give up after a minute.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline &&
         !(fs::exists(part, ec) && fs::file_size(part, ec) > 40000))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  ASSERT_TRUE(fs::exists(part));
  EXPECT_FALSE(fs::exists(out / "trajectory.h5"))
      << "a killed run left a file under its final name";
  // Whether HDF5 can still open the .part depends on where the kill landed (mid-write or
  // between frames): not checked, see docs/file-formats.md.
}

}  // namespace
}  // namespace macromd
