// Guards before work, through the real binary: what cannot work is refused by `check` and by
// `run` with exit status 2, the file:line:column of its cause and nothing written (memory that
// is not there, a step count that overflows, a box or forces that overflow doubles, a name with
// a line break); names are quoted in CSV as RFC 4180 says. Each file in bad_guards/ starts with
//   # expect: <line>:<column>: <part of the message>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

using testing::Result;
Result macromd(const std::string& arguments) { return testing::run_macromd(arguments); }

const fs::path kBad = fs::path(MACROMD_TEST_DATA) / "bad_guards";
const std::string kQuickstart = fs::path(MACROMD_SOURCE_DIR) / "examples/quickstart.toml";
const std::string kMinimal = fs::path(MACROMD_SOURCE_DIR) / "tests/scenario/minimal.toml";

std::vector<std::string> bad_files() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kBad))
    if (e.path().extension() == ".toml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string expectation(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  EXPECT_EQ(first.rfind(prefix, 0), 0u) << file << " lacks an expect line";
  return first.substr(std::min(first.size(), prefix.size()));
}

class BadGuard : public ::testing::TestWithParam<std::string> {};

TEST_P(BadGuard, CheckAndRunExitTwoAtThePositionAndWriteNothing) {
  const fs::path file = kBad / GetParam();
  const std::string expected = "error: " + file.string() + ":" + expectation(file);
  const Result check = macromd(fmt::format("check '{}'", file.string()));
  EXPECT_EQ(check.status, 2) << check.output;
  EXPECT_NE(check.output.find(expected), std::string::npos)
      << "expected: " << expected << "\n     got: " << check.output;
  testing::TempDir dir("macromd_bad_guard");
  const fs::path out = dir.path() / "run";
  const Result run = macromd(fmt::format("run '{}' --out '{}'", file.string(), out.string()));
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find(expected), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused scenario left a run directory";
}

INSTANTIATE_TEST_SUITE_P(Files, BadGuard, ::testing::ValuesIn(bad_files()), [](const auto& info) {
  std::string name = info.param.substr(0, info.param.size() - 5);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

TEST(Guards, MemoryRefusalsSayTheEstimateAndWhatItIsMadeOf) {
  const Result body =
      macromd(fmt::format("check '{}'", (kBad / "body-of-1e10-particles.toml").string()));
  EXPECT_NE(body.output.find("body 'big' (about 1.15e+10 particles)"), std::string::npos)
      << body.output;
  EXPECT_NE(body.output.find(" TB"), std::string::npos) << body.output;
  const Result profile =
      macromd(fmt::format("check '{}'", (kBad / "profile-of-1e12-bins.toml").string()));
  EXPECT_NE(profile.output.find("profile 'fine' (1e+12 bins)"), std::string::npos)
      << profile.output;
  EXPECT_NE(profile.output.find(" TB of memory"), std::string::npos) << profile.output;
}

TEST(Guards, MaxMemoryOverridesTheAvailableMemory) {
  const Result small = macromd(fmt::format("check '{}' --max-memory 1K", kMinimal));
  EXPECT_EQ(small.status, 2) << small.output;
  EXPECT_NE(small.output.find("more than the 1.02 kB available (--max-memory)"), std::string::npos)
      << small.output;
  const Result enough = macromd(fmt::format("check '{}' --max-memory 2G", kMinimal));
  EXPECT_EQ(enough.status, 0) << enough.output;
  EXPECT_NE(enough.output.find("2.15 GB available (--max-memory)"), std::string::npos)
      << enough.output;
  const Result bad = macromd(fmt::format("check '{}' --max-memory lots", kMinimal));
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--max-memory 'lots': expected a size"), std::string::npos)
      << bad.output;
}

TEST(Guards, CheckTellsTheAvailableMemoryItMeasured) {
  const Result r = macromd(fmt::format("check '{}'", kMinimal));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("memory estimated before building: "), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("(MemAvailable in /proc/meminfo)") != std::string::npos ||
              r.output.find("cgroup memory limit)") != std::string::npos)
      << r.output;
}

// The step count of a stage near 2^63 overflowed when added to the start step: the stage was
// skipped and the run said "completed".
TEST(Guards, StepCountThatWouldOverflowIsRefusedNotSkipped) {
  for (const char* command : {"check", "run"}) {
    testing::TempDir dir("macromd_steps");
    const Result r = macromd(
        fmt::format("{} '{}' --set stage.press.steps=9223372036854775807{}", command, kQuickstart,
                    std::string(command) == "run" ? " --out '" + dir.file("run") + "'" : ""));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("stage 'press'.steps: 9223372036854775807 is too many steps"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir.file("run")));
  }
}

// A tool named with a comma and quotes: thermo.csv's header has as many fields as its rows when
// read by Python's csv module (RFC 4180).
TEST(Guards, NamesWithCommasAndQuotesAreQuotedInThermoCsv) {
  testing::TempDir dir("macromd_names");
  const fs::path out = dir.path() / "run";
  const Result r = macromd(fmt::format(
      "run --quiet '{}' --out '{}' --set stage.settle.steps=20 --set stage.press.steps=20 "
      "--set 'body.tool.name=\"press, \\\"big\\\" one\"' --set output.thermo=10",
      kQuickstart, out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string script = fmt::format(
      "import csv; rows = list(csv.reader(open('{}'))); "
      "assert len(set(map(len, rows))) == 1, [len(x) for x in rows]; "
      "print([h for h in rows[0] if h.startswith('tool.')][0])",
      (out / "thermo.csv").string());
  FILE* p = popen(("/usr/bin/python3 -c \"" + script + "\" 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, p)) output += buffer;
  EXPECT_EQ(pclose(p), 0) << output;
  EXPECT_EQ(output, "tool.press, \"big\" one.force_x\n");
}

}  // namespace
}  // namespace macromd
