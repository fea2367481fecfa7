// How a run ends, through the real binary: stopped by SIGTERM or SIGINT (exit 143, 130, status
// "interrupted", thermo whole to its last row), stopped by a full disk, a file-size limit or a
// folder it cannot write (exit 1, a message naming the file, status "failed", nothing written
// before damaged), or gone unstable (exit 3, status "unstable", the last finite state beside
// the message). docs/reliability.md lists these guarantees.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "macromd/app/manifest.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/extxyz.hpp"
#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

using testing::read_text;

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

nlohmann::json manifest_of(const fs::path& run) {
  return nlohmann::json::parse(read_text(run / "manifest.json"));
}

// A 2D slab that runs for as long as it is let: a thermo row every 10 steps.
std::string long_scenario(const std::string& extra = "") {
  return R"([simulation]
dimension = 2

[[stage]]
steps = 100000000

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

[output]
thermo = 10
)" + extra;
}

// Starts `macromd run --quiet scenario --out out` in the background, output to `log`.
pid_t start_run(const fs::path& scenario, const fs::path& out, const fs::path& log) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    setenv("OMP_NUM_THREADS", "1", 1);
    execl(MACROMD_BINARY, MACROMD_BINARY, "run", "--quiet", scenario.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Waits (at most a minute) until the file holds at least `lines` lines.
bool wait_for_lines(const fs::path& file, std::size_t lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (lines_of(read_text(file)).size() >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

void expect_interrupted_by(int signal_number, int expected_status, const char* name) {
  testing::TempDir dir("macromd_signal");
  const fs::path scenario = dir.path() / "slab.toml";
  std::ofstream(scenario) << long_scenario();
  const fs::path out = dir.path() / "run";
  const fs::path log = dir.path() / "log.txt";
  const pid_t pid = start_run(scenario, out, log);
  ASSERT_GT(pid, 0);
  const fs::path thermo = out / "thermo.csv.part";
  ASSERT_TRUE(wait_for_lines(thermo, 30)) << read_text(log);
  kill(pid, signal_number);
  int raw = 0;
  waitpid(pid, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw)) << "killed by the signal instead of stopping: " << read_text(log);
  EXPECT_EQ(WEXITSTATUS(raw), expected_status) << read_text(log);

  const std::vector<std::string> message = lines_of(read_text(log));
  ASSERT_EQ(message.size(), 1u) << read_text(log);
  EXPECT_NE(message[0].find(fmt::format("interrupted: stopped by {} at step", name)),
            std::string::npos)
      << message[0];

  const nlohmann::json m = manifest_of(out);
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_EQ(m["exit_status"], expected_status);
  EXPECT_NE(m["error"].get<std::string>().find(name), std::string::npos) << m.dump();
  const std::int64_t steps = m["steps"].get<std::int64_t>();
  EXPECT_GT(steps, 0);

  // Every row whole, and the last one is the last thermo step the run reached: nothing lost
  // in a buffer.
  EXPECT_FALSE(fs::exists(out / "thermo.csv")) << "an unfinished log took its final name";
  const std::string text = read_text(thermo);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const std::vector<std::string> rows = lines_of(text);
  const auto fields = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',');
  };
  for (const std::string& row : rows) EXPECT_EQ(fields(row), fields(rows.front())) << row;
  EXPECT_EQ(std::stoll(rows.back().substr(0, rows.back().find(','))), steps - steps % 10)
      << "thermo stops at " << rows.back() << " but the run reached step " << steps;
}

TEST(RunEnd, SigtermStopsAtAStepBoundaryWithStatus143AndThermoWhole) {
  expect_interrupted_by(SIGTERM, 143, "SIGTERM");
}

TEST(RunEnd, SigintStopsAtAStepBoundaryWithStatus130AndThermoWhole) {
  expect_interrupted_by(SIGINT, 130, "SIGINT");
}

// What a failing write must leave: exit 1, a message naming the file, the manifest saying
// "failed" with that reason, the files written before it intact, growing files whole up to
// their last frame.
void expect_failed_write(const testing::Result& r, const fs::path& out, const std::string& file,
                         const std::string& reason) {
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("error: cannot write"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((out / file).string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(reason), std::string::npos) << r.output;
  const nlohmann::json m = manifest_of(out);
  EXPECT_EQ(m["status"], "failed");
  EXPECT_EQ(m["exit_status"], 1);
  EXPECT_NE(m["error"].get<std::string>().find((out / file).string()), std::string::npos)
      << m.dump();
  EXPECT_GT(m["steps"].get<std::int64_t>(), 0);
  // Written before the failure: still whole.
  EXPECT_NE(read_text(out / "scenario.resolved.toml").find("[simulation]"), std::string::npos);
  const std::vector<XyzFrame> frames = read_extxyz((out / "trajectory.extxyz.part").string());
  EXPECT_GE(frames.size(), 1u);
  const std::string thermo = read_text(out / "thermo.csv.part");
  ASSERT_FALSE(thermo.empty());
  EXPECT_EQ(thermo.back(), '\n');
}

const std::string kTrajectory = R"(
[[output.trajectory]]
format = "extxyz"
every = 10
)";

// `ulimit -f`: SIGXFSZ is ignored, so the write that passes the limit fails with EFBIG instead
// of the process dying with status 153 and no word.
TEST(RunEnd, FileSizeLimitIsAnErrorNamingTheFile) {
  testing::TempDir dir("macromd_fsize");
  const fs::path scenario = dir.path() / "slab.toml";
  std::ofstream(scenario) << long_scenario(kTrajectory);
  const fs::path out = dir.path() / "run";
  // 256 blocks of 1 KiB: the trajectory (~8 kB a frame) passes it after a few dozen frames.
  const testing::Result r = testing::run_macromd(fmt::format(
      "--version >/dev/null && ulimit -f 256 && OMP_NUM_THREADS=1 {} run --quiet '{}' --out '{}'",
      MACROMD_BINARY, scenario.string(), out.string()));
  expect_failed_write(r, out, "trajectory.extxyz", "File too large");
  EXPECT_LE(fs::file_size(out / "trajectory.extxyz.part"), 256u * 1024u);
}

// A shell command run in a private mount namespace (the mounts vanish with it); "" when this
// machine does not allow one.
std::string in_mount_namespace(const std::string& script) {
  const std::string probe = "unshare -rm --propagation private true 2>/dev/null && echo yes";
  FILE* p = popen(probe.c_str(), "r");
  char buffer[8] = {};
  const bool ok = p && std::fgets(buffer, sizeof buffer, p) && std::string(buffer) == "yes\n";
  if (p) pclose(p);
  if (!ok) return "";
  return fmt::format("unshare -rm --propagation private sh -c '{}'", script);
}

// A full disk: a 192 KiB tmpfs. The run's files stay readable because the test copies them out
// of the namespace before it ends.
TEST(RunEnd, FullDiskIsAnErrorNamingTheFileAndTheManifestTellsIt) {
  testing::TempDir dir("macromd_full");
  const fs::path scenario = dir.path() / "slab.toml";
  std::ofstream(scenario) << long_scenario(kTrajectory);
  const fs::path disk = dir.path() / "disk";
  fs::create_directories(disk);
  const fs::path copy = dir.path() / "copy";
  const std::string command = in_mount_namespace(fmt::format(
      "mount -t tmpfs -o size=192k tmpfs {0} && OMP_NUM_THREADS=1 {1} run --quiet {2} --out "
      "{0}/run; status=$?; cp -a {0}/run {3}; exit $status",
      disk.string(), MACROMD_BINARY, scenario.string(), copy.string()));
  if (command.empty()) GTEST_SKIP() << "no mount namespace here (unshare -rm refused)";
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  testing::Result r;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, p)) r.output += buffer;
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  // The message names the file inside the mount; the copy is what the test reads.
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((disk / "run").string()), std::string::npos) << r.output;
  const nlohmann::json m = manifest_of(copy);
  EXPECT_EQ(m["status"], "failed") << m.dump();
  EXPECT_EQ(m["exit_status"], 1);
  EXPECT_NE(m["error"].get<std::string>().find("No space left on device"), std::string::npos);
  EXPECT_NE(read_text(copy / "scenario.resolved.toml").find("[simulation]"), std::string::npos);
  EXPECT_GE(read_extxyz((copy / "trajectory.extxyz.part").string()).size(), 1u);
  const std::string thermo = read_text(copy / "thermo.csv.part");
  ASSERT_FALSE(thermo.empty());
  EXPECT_EQ(thermo.back(), '\n');
}

// A folder it may not write: refused at once with exit 1 and the folder's name, and a run
// directory already there is left as it was.
TEST(RunEnd, ReadOnlyFolderIsAnErrorNamingItAndKeepsWhatIsThere) {
  testing::TempDir dir("macromd_readonly");
  const fs::path scenario = dir.path() / "slab.toml";
  std::ofstream(scenario) << long_scenario();
  const fs::path short_scenario = dir.path() / "short.toml";
  std::string text = long_scenario();
  text.replace(text.find("100000000"), 9, "20");
  std::ofstream(short_scenario) << text;
  const fs::path folder = dir.path() / "ro";
  const fs::path run = folder / "run";
  ASSERT_EQ(testing::run_macromd(
                fmt::format("run --quiet '{}' --out '{}'", short_scenario.string(), run.string()))
                .status,
            0);
  const std::string before = read_text(run / "thermo.csv");
  ASSERT_FALSE(before.empty());

  // Root ignores permissions: it needs a read-only mount (bound over the folder) instead.
  const bool root = geteuid() == 0;
  std::string command;
  const std::string runs = fmt::format(
      "OMP_NUM_THREADS=1 {0} run --quiet {1} --out {2}/fresh; echo status=$?; OMP_NUM_THREADS=1 "
      "{0} run --quiet {1} --out {2}/run --force; echo status=$?",
      MACROMD_BINARY, scenario.string(), folder.string());
  if (root) {
    command =
        in_mount_namespace(fmt::format("mount --bind -o ro {0} {0} && {1}", folder.string(), runs));
    if (command.empty())
      GTEST_SKIP() << "root without a mount namespace cannot make a folder read-only";
  } else {
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
    fs::permissions(run, fs::perms::owner_read | fs::perms::owner_exec);
    command = "sh -c '" + runs + "'";
  }
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, p)) output += buffer;
  pclose(p);
  if (!root) {
    fs::permissions(folder, fs::perms::owner_all);
    fs::permissions(run, fs::perms::owner_all);
  }
  EXPECT_NE(output.find((folder / "fresh").string()), std::string::npos) << output;
  EXPECT_EQ(output.find("status=0"), std::string::npos) << output;
  EXPECT_NE(output.find("status=1\n"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(folder / "fresh"));
  EXPECT_EQ(read_text(run / "thermo.csv"), before) << "the earlier run was damaged";
  EXPECT_EQ(manifest_of(run)["status"], "completed");
}

// A slab pulled down by a gravity far too strong for the timestep: after a dozen steps one step
// moves its particles further than the neighbour list can follow. Exit 3, status "unstable",
// and the last state that was finite written beside the message.
TEST(RunEnd, UnstableRunExitsThreeAndLeavesItsLastFiniteState) {
  testing::TempDir dir("macromd_unstable");
  const fs::path scenario = dir.path() / "fall.toml";
  std::ofstream(scenario) << R"([simulation]
dimension = 2

[[stage]]
steps = 2000

[box]
hi = [20.16, 20.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
name = "slab"
species = "a"
shape = { type = "rectangle", lo = [0, 10], hi = [20.16, 15] }
lattice = { type = "hex", spacing = 1.12 }

[[gravity]]
g = [0, -400]
)";
  const fs::path out = dir.path() / "run";
  const testing::Result r = testing::run_macromd(
      fmt::format("run --quiet '{}' --out '{}'", scenario.string(), out.string()));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("went unstable at step"), std::string::npos) << r.output;
  const fs::path good = out / "last_good.extxyz";
  EXPECT_NE(r.output.find(good.string()), std::string::npos) << r.output;
  const nlohmann::json m = manifest_of(out);
  EXPECT_EQ(m["status"], "unstable");
  EXPECT_EQ(m["exit_status"], 3);
  const std::vector<XyzFrame> frames = read_extxyz(good.string());
  ASSERT_EQ(frames.size(), 1u);
  const XyzFrame& f = frames[0];
  EXPECT_EQ(f.info.at("Velocity"), "half_step");
  EXPECT_LE(std::stoll(f.info.at("Step")), m["steps"].get<std::int64_t>());
  const XyzColumn* pos = f.find("pos");
  const XyzColumn* velo = f.find("velo");
  ASSERT_TRUE(pos && velo);
  EXPECT_GT(f.n, 1u);
  for (const double x : pos->real) EXPECT_TRUE(std::isfinite(x));
  for (const double v : velo->real) EXPECT_TRUE(std::isfinite(v));
}

// When the atomic rewrite of the manifest is refused (here: its temporary name is taken by a
// folder; on a full disk: no room for a new file), the last manifest is written over the first
// in the room the first one reserved, and the failure is still reported.
TEST(RunEnd, ManifestTellsItsStatusInPlaceWhenItCannotBeRewritten) {
  testing::TempDir dir("macromd_manifest");
  const std::string path = dir.file("manifest.json");
  Manifest m;
  m.name = "run";
  write_manifest(path, m);
  const auto reserved = fs::file_size(path);
  fs::create_directory(path + ".tmp");
  m.status = "failed";
  m.error = "cannot write trajectory.extxyz: No space left on device";
  m.exit_status = 1;
  try {
    write_manifest(path, m);
    FAIL() << "the refused rewrite was not reported";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("written over the first manifest instead"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(fs::file_size(path), reserved);
  const nlohmann::json j = manifest_of(dir.path());
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["error"], m.error);
}

}  // namespace
}  // namespace macromd
