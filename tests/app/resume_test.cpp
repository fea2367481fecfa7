// Checkpoints and `macromd resume`, through the real binary: a run continued from any of its
// checkpoints, after SIGTERM, SIGINT or SIGKILL at any moment, ends with a run directory
// byte-identical to the uninterrupted run's (all but manifest.json, checkpoints/ and the lock).
// Damaged and foreign checkpoints are refused with a message, and the previous one is used.
// docs/reliability.md lists these guarantees.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

using testing::read_text;

namespace fs = std::filesystem;
using testing::run_macromd;

const std::string kExamples = std::string(MACROMD_SOURCE_DIR) + "/examples";

// Every file a run wrote, by path relative to the run directory, but those a resume rewrites
// by design: the manifest, the lock and the checkpoints.
std::map<std::string, std::string> outputs_of(const fs::path& run) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(run)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), run);
    const std::string name = relative.generic_string();
    if (name == "manifest.json" || name == "macromd.lock" || name.starts_with("checkpoints/"))
      continue;
    files[name] = read_text(entry.path());
  }
  return files;
}

// Byte for byte, file by file, naming those that differ. `other_checkpoints`: the runs differ
// in their [output.checkpoint] settings, and so in scenario.resolved.toml.
void expect_same_outputs(const fs::path& expected, const fs::path& actual,
                         bool other_checkpoints = false) {
  auto a = outputs_of(expected);
  auto b = outputs_of(actual);
  if (other_checkpoints) {
    a.erase("scenario.resolved.toml");
    b.erase("scenario.resolved.toml");
  }
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, bytes] : a) names_a.push_back(name);
  for (const auto& [name, bytes] : b) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b) << "the resumed run wrote other files";
  for (const auto& [name, bytes] : a)
    EXPECT_TRUE(bytes == b.at(name))
        << name << " differs (" << bytes.size() << " against " << b.at(name).size() << " bytes)";
}

nlohmann::json manifest_of(const fs::path& run) {
  return nlohmann::json::parse(read_text(run / "manifest.json"));
}

// What a run killed outright leaves in its manifest: "running".
void mark_killed(const fs::path& run) {
  nlohmann::json m = manifest_of(run);
  m["status"] = "running";
  std::ofstream(run / "manifest.json") << m.dump();
}

std::vector<fs::path> checkpoints_of(const fs::path& run) {
  std::vector<fs::path> files;
  if (!fs::exists(run / "checkpoints")) return files;
  for (const auto& entry : fs::directory_iterator(run / "checkpoints"))
    if (entry.path().extension() == ".mdcp") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A 2D slab on a base with a thermostat stage, then a Langevin stage, writing every file
// format but H5MD: the state of every step operation and every output is in a checkpoint.
std::string everything_scenario() {
  return R"([simulation]
name = "everything"
dimension = 2
seed = 11

[[stage]]
name = "settle"
steps = 200
thermostat = { temperature = 0.2, every = 10 }

[[stage]]
name = "langevin"
steps = 300
thermostat = { type = "langevin", temperature = 0.3, damping = 1.0 }

[box]
hi = [24.0, 20.0]
boundary = ["periodic", "reflecting"]

[[species]]
name = "a"

[[body]]
name = "base"
species = "a"
role = "fixed"
shape = { type = "rectangle", lo = [0, 0], hi = [24, 2] }
lattice = { type = "hex", spacing = 1.2 }

[[body]]
name = "slab"
species = "a"
shape = { type = "rectangle", lo = [0, 3], hi = [24, 12] }
lattice = { type = "hex", spacing = 1.2 }
temperature = 0.2

[output]
thermo = 10

[[output.trajectory]]
format = "extxyz"
every = 50

[[output.trajectory]]
format = "lammps-dump"
every = 40
columns = ["id", "species", "position", "velocity", "force", "potential_energy"]

[[output.trajectory]]
format = "vtu"
every = 100

[[output.trajectory]]
format = "lammps-data"
every = 250

[[output.image]]
every = 100
size = [160, 120]
color_by = "speed"
movie = false

[[output.field]]
every = 10
samples = 5
cell_size = 4.0
images = ["temperature"]
size = [128, 96]

[[output.profile]]
every = 10
samples = 4
start = [12, 0.5]
end = [12, 19.5]
bins = 10
width = 4

[[output.probe]]
every = 5
samples = 2
points = [[6, 6], [18, 8]]
radius = 2.0
)";
}

struct Case {
  std::string name;
  std::string scenario;  // a file
  std::string sets;      // --set options that make it short
};

class ResumeFixture : public ::testing::Test {
 protected:
  testing::TempDir dir_{"macromd_resume"};

  fs::path write_scenario(const std::string& text) {
    const fs::path file = dir_.path() / "scenario.toml";
    std::ofstream(file) << text;
    return file;
  }
  // The uninterrupted run, without checkpoints.
  fs::path reference(const Case& c) {
    const fs::path out = dir_.path() / (c.name + "-reference");
    const auto r =
        run_macromd(fmt::format("run --quiet {} {} --out {}", c.scenario, c.sets, out.string()));
    EXPECT_EQ(r.status, 0) << r.output;
    return out;
  }
};

// A run writing a checkpoint every `every` steps changes nothing in the results; resumed from
// each of its checkpoints in turn (the newer ones removed, as if it had been killed there),
// it ends byte-identical to the uninterrupted run.
void expect_resumes_from_every_checkpoint(const Case& c, const fs::path& ref, const fs::path& root,
                                          int every) {
  const fs::path out = root / (c.name + "-checkpointed");
  const std::string sets = fmt::format(
      "{} --set output.checkpoint.every={} --set output.checkpoint.keep=1000", c.sets, every);
  const auto r =
      run_macromd(fmt::format("run --quiet {} {} --out {}", c.scenario, sets, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  expect_same_outputs(ref, out, /*other_checkpoints=*/true);
  const std::vector<fs::path> all = checkpoints_of(out);
  ASSERT_GE(all.size(), 3u);
  // From the newest to the oldest: each resume leaves a complete run again.
  for (std::size_t k = all.size(); k-- > 0;) {
    const fs::path copy = root / fmt::format("{}-from-{}", c.name, k);
    fs::copy(out, copy, fs::copy_options::recursive);
    for (std::size_t newer = k + 1; newer < all.size(); ++newer)
      fs::remove(copy / "checkpoints" / all[newer].filename());
    mark_killed(copy);
    const auto resumed = run_macromd("resume --quiet " + copy.string());
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    expect_same_outputs(out, copy);
    const nlohmann::json m = manifest_of(copy);
    EXPECT_EQ(m["status"], "completed");
    EXPECT_TRUE(m.contains("resumed")) << m.dump();
    fs::remove_all(copy);
    if (::testing::Test::HasFailure()) return;
  }
}

TEST_F(ResumeFixture, EveryOutputFormatFieldsImagesThermostatAndLangevin) {
  const Case c{"everything", write_scenario(everything_scenario()).string(), ""};
  expect_resumes_from_every_checkpoint(c, reference(c), dir_.path(), 70);
}

TEST_F(ResumeFixture, QuickstartToolRun) {
  const Case c{"quickstart", kExamples + "/quickstart.toml",
               "--set stage.settle.steps=150 --set stage.press.steps=250 "
               "--set 'output.trajectory=[{format=\"extxyz\", every=100}]'"};
  expect_resumes_from_every_checkpoint(c, reference(c), dir_.path(), 90);
}

TEST_F(ResumeFixture, BondedFallingSheet) {
  const Case c{"sheet", kExamples + "/fig9-falling-sheet.toml",
               "--set stage.fall.steps=600 --set output.image=[]"};
  expect_resumes_from_every_checkpoint(c, reference(c), dir_.path(), 150);
}

// Checkpoints by wall time: a few milliseconds apart here (30 minutes by default). Where they
// fall depends on the machine's speed, and still the results do not.
TEST_F(ResumeFixture, CheckpointsByWallTimeChangeNothing) {
  const Case c{"minutes", write_scenario(everything_scenario()).string(), ""};
  const fs::path ref = reference(c);
  const fs::path out = dir_.path() / "by-minutes";
  const auto r = run_macromd(
      fmt::format("run --quiet {} --out {} --set output.checkpoint.minutes=0.0002 --set "
                  "output.checkpoint.keep=1000",
                  c.scenario, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_GE(checkpoints_of(out).size(), 2u);
  expect_same_outputs(ref, out, /*other_checkpoints=*/true);
}

// 3D: an fcc block pressed by a tool, with trajectories, a field and a probe.
TEST_F(ResumeFixture, ThreeDimensionalBlockUnderATool) {
  const Case c{"block3d",
               write_scenario(R"([simulation]
name = "block3d"
dimension = 3
seed = 5

[[stage]]
steps = 300

[box]
hi = [10.0, 10.0, 12.0]
boundary = ["reflecting", "reflecting", "reflecting"]

[[species]]
name = "a"

[[body]]
name = "block"
species = "a"
shape = { type = "box", lo = [1, 1, 0.5], hi = [9, 9, 6] }
lattice = { type = "fcc", density = 0.8442 }
temperature = 0.3

[[body]]
name = "tool"
species = "a"
role = "tool"
velocity = [0, 0, -0.5]
shape = { type = "box", lo = [3, 3, 7.5], hi = [7, 7, 9] }
lattice = { type = "fcc", density = 0.8442 }

[output]
thermo = 10

[[output.trajectory]]
format = "extxyz"
every = 50

[[output.trajectory]]
format = "vtu"
every = 100

[[output.field]]
every = 10
samples = 3
cell_size = 2.0

[[output.probe]]
every = 5
samples = 2
points = [[5, 5, 3]]
radius = 2.0
)")
                   .string(),
               ""};
  expect_resumes_from_every_checkpoint(c, reference(c), dir_.path(), 70);
}

// Starts `macromd run` in the background; its output goes to `log`.
pid_t start(const std::vector<std::string>& arguments, const fs::path& log) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    setenv("OMP_NUM_THREADS", "1", 1);
    std::vector<char*> argv = {const_cast<char*>(MACROMD_BINARY)};
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(MACROMD_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

bool wait_for(const std::function<bool()>& ready, double seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The same slab, long enough to be stopped while it runs.
std::string long_everything() {
  std::string text = everything_scenario();
  const auto at = text.find("steps = 300");
  text.replace(at, 11, "steps = 1800");
  return text;
}

// Stops a run with `signal_number` while it writes, and resumes it.
void expect_signal_then_resume(const fs::path& root, const fs::path& scenario, const fs::path& ref,
                               int signal_number, int expected_status) {
  const fs::path out = root / fmt::format("signal-{}", signal_number);
  const fs::path log = root / "log.txt";
  const pid_t pid = start({"run", "--quiet", scenario.string(), "--out", out.string()}, log);
  ASSERT_TRUE(wait_for([&] { return read_text(out / "thermo.csv.part").size() > 30000; }))
      << read_text(log);
  kill(pid, signal_number);
  int raw = 0;
  waitpid(pid, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw)) << read_text(log);
  EXPECT_EQ(WEXITSTATUS(raw), expected_status) << read_text(log);
  EXPECT_EQ(manifest_of(out)["status"], "interrupted");
  EXPECT_EQ(checkpoints_of(out).size(), 1u) << "a signal writes a checkpoint";
  EXPECT_NE(read_text(log).find("macromd resume"), std::string::npos) << read_text(log);
  const auto resumed = run_macromd("resume --quiet " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  expect_same_outputs(ref, out);
}

TEST_F(ResumeFixture, SigtermAndSigintWriteACheckpointThatResumesExactly) {
  const Case c{"long", write_scenario(long_everything()).string(), ""};
  const fs::path ref = reference(c);
  expect_signal_then_resume(dir_.path(), c.scenario, ref, SIGTERM, 143);
  expect_signal_then_resume(dir_.path(), c.scenario, ref, SIGINT, 130);
}

// Really killed (SIGKILL: no handler runs) at 20 random moments after its first checkpoint,
// and resumed each time: every output byte-identical to the uninterrupted run's. A moment is a
// random point of the run's progress (its thermo rows) plus a random delay under a
// millisecond, so that the kill falls inside the run however fast the machine is.
TEST_F(ResumeFixture, TwentyRunsKilledAtRandomMomentsResumeExactly) {
  const Case c{"killed", write_scenario(long_everything()).string(),
               "--set output.checkpoint.every=100"};
  const fs::path ref = reference(c);
  std::mt19937 random(20261217);
  // 2000 steps, a thermo row every 10: lines 14 ... 160 lie after the first checkpoint (step
  // 100) and well before the end.
  std::uniform_int_distribution<std::size_t> rows(14, 160);
  std::uniform_int_distribution<int> pause_us(0, 1000);
  for (int run = 0; run < 20; ++run) {
    const fs::path out = dir_.path() / fmt::format("killed-{}", run);
    const fs::path log = dir_.path() / "log.txt";
    const pid_t pid = start({"run", "--quiet", c.scenario, "--out", out.string(), "--set",
                             "output.checkpoint.every=100"},
                            log);
    const std::size_t at = rows(random);
    ASSERT_TRUE(wait_for([&] {
      const std::string thermo = read_text(out / "thermo.csv.part");
      return static_cast<std::size_t>(std::count(thermo.begin(), thermo.end(), '\n')) >= at;
    })) << read_text(log);
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us(random)));
    kill(pid, SIGKILL);
    int raw = 0;
    waitpid(pid, &raw, 0);
    const auto resumed = run_macromd("resume --quiet " + out.string());
    ASSERT_EQ(resumed.status, 0) << "run " << run << ": " << resumed.output;
    expect_same_outputs(ref, out);
    if (HasFailure()) return;
    fs::remove_all(out);
  }
}

// The newest checkpoint damaged (one bit flipped) or cut short: refused with its reason, and
// the one before it used; the run still ends exactly as the uninterrupted one.
TEST_F(ResumeFixture, ADamagedOrTruncatedCheckpointIsRejectedAndThePreviousOneUsed) {
  const Case c{"damaged", write_scenario(everything_scenario()).string(),
               "--set output.checkpoint.every=100"};
  const fs::path ref = reference(c);
  for (const bool truncate : {false, true}) {
    const fs::path out = dir_.path() / fmt::format("damaged-{}", truncate);
    const auto r =
        run_macromd(fmt::format("run --quiet {} {} --out {}", c.scenario, c.sets, out.string()));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::vector<fs::path> kept = checkpoints_of(out);
    ASSERT_EQ(kept.size(), 2u) << "keep = 2 by default";
    std::string bytes = read_text(kept.back());
    if (truncate)
      bytes.resize(bytes.size() / 2);
    else
      bytes[bytes.size() / 3] ^= 0x10;
    std::ofstream(kept.back(), std::ios::binary | std::ios::trunc) << bytes;
    mark_killed(out);
    const auto resumed = run_macromd("resume --quiet " + out.string());
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_NE(resumed.output.find(truncate ? "is truncated" : "is damaged"), std::string::npos)
        << resumed.output;
    EXPECT_NE(resumed.output.find("using an older checkpoint"), std::string::npos)
        << resumed.output;
    EXPECT_EQ(manifest_of(out)["resumed"]["step"], 400) << manifest_of(out).dump();
    expect_same_outputs(ref, out);
  }
}

// H5MD is written in place by HDF5: its datasets, not its bytes, must match (as h5diff sees
// them), after a resume from a checkpoint in the middle that cuts every series back.
TEST_F(ResumeFixture, H5mdDatasetsMatchAfterAResume) {
  const std::string h5md =
      "\n[[output.trajectory]]\nformat = \"h5md\"\nevery = 30\n"
      "columns = [\"id\", \"species\", \"position\", \"velocity\", \"force\"]\n";
  const Case c{"h5md", write_scenario(everything_scenario() + h5md).string(), ""};
  const fs::path ref = reference(c);
  const fs::path out = dir_.path() / "h5md-checkpointed";
  ASSERT_EQ(run_macromd(fmt::format("run --quiet {} --out {} --set output.checkpoint.every=70 "
                                    "--set output.checkpoint.keep=100",
                                    c.scenario, out.string()))
                .status,
            0);
  const std::vector<fs::path> all = checkpoints_of(out);
  ASSERT_GE(all.size(), 4u);
  for (std::size_t newer = 3; newer < all.size(); ++newer) fs::remove(all[newer]);
  mark_killed(out);
  const auto resumed = run_macromd("resume --quiet " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(manifest_of(out)["resumed"]["step"], 210);
  auto a = outputs_of(ref), b = outputs_of(out);
  ASSERT_TRUE(a.count("trajectory.h5") && b.count("trajectory.h5"));
  for (const char* name : {"trajectory.h5", "scenario.resolved.toml"}) {  // checkpoint settings
    a.erase(name);
    b.erase(name);
  }
  EXPECT_TRUE(a == b) << "the other outputs differ";
  const std::string compare = fmt::format(
      "/usr/bin/python3 -c \"import sys, h5py, numpy as np\n"
      "a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])\n"
      "names = []\n"
      "a.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)\n"
      "seen = []\n"
      "b.visititems(lambda n, o: seen.append(n) if isinstance(o, h5py.Dataset) else None)\n"
      "assert sorted(names) == sorted(seen), (names, seen)\n"
      "for n in names:\n"
      "    assert a[n].shape == b[n].shape, (n, a[n].shape, b[n].shape)\n"
      "    assert np.array_equal(a[n][()], b[n][()], equal_nan=a[n].dtype.kind == 'f'), n\n"
      "print(len(names), 'datasets equal')\" {} {} 2>&1",
      (ref / "trajectory.h5").string(), (out / "trajectory.h5").string());
  FILE* pipe = popen(compare.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string said;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) said += buffer;
  EXPECT_EQ(pclose(pipe), 0) << said;
  EXPECT_NE(said.find("datasets equal"), std::string::npos) << said;
}

TEST_F(ResumeFixture, ACheckpointOfAnotherScenarioIsRefused) {
  const fs::path scenario = write_scenario(everything_scenario());
  const fs::path a = dir_.path() / "a";
  const fs::path b = dir_.path() / "b";
  ASSERT_EQ(run_macromd(fmt::format("run --quiet {} --out {} --set output.checkpoint.every=100",
                                    scenario.string(), a.string()))
                .status,
            0);
  ASSERT_EQ(run_macromd(fmt::format("run --quiet {} --out {} --set simulation.seed=12 --set "
                                    "output.checkpoint.every=100",
                                    scenario.string(), b.string()))
                .status,
            0);
  const auto complete = run_macromd("resume " + b.string());
  EXPECT_EQ(complete.status, 2) << complete.output;
  EXPECT_NE(complete.output.find("is complete: there is nothing to resume"), std::string::npos)
      << complete.output;
  mark_killed(a);
  mark_killed(b);
  fs::remove_all(b / "checkpoints");
  fs::copy(a / "checkpoints", b / "checkpoints");
  const auto r = run_macromd("resume " + b.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("was written for another scenario"), std::string::npos) << r.output;
  const auto none = run_macromd("resume " + (dir_.path() / "missing").string());
  EXPECT_NE(none.status, 0);
  fs::remove_all(a / "checkpoints");
  const auto empty = run_macromd("resume " + a.string());
  EXPECT_EQ(empty.status, 2) << empty.output;
  EXPECT_NE(empty.output.find("no checkpoint"), std::string::npos) << empty.output;
}

}  // namespace
}  // namespace macromd
