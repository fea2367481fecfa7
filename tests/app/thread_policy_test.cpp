// The OpenMP wait policy a run gets (app/thread_policy.hpp): PASSIVE unless the user chose one,
// as the manifest tells.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// Runs 20 steps of the quickstart with `environment` in front of the binary; returns the manifest's
// omp_wait_policy.
std::string wait_policy_of_run(const std::string& environment, const fs::path& out) {
  const std::string command =
      "env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT " + environment + " " + MACROMD_BINARY +
      " run --quiet " + MACROMD_SOURCE_DIR +
      "/examples/quickstart.toml --set stage.settle.steps=10 --set stage.press.steps=10 --out " +
      out.string() + " 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  std::ifstream in(out / "manifest.json");
  return nlohmann::json::parse(in)["omp_wait_policy"].get<std::string>();
}

TEST(ThreadPolicy, PassiveByDefaultAndTheUsersChoiceKept) {
  testing::TempDir dir("macromd_wait_policy");
  EXPECT_EQ(wait_policy_of_run("OMP_NUM_THREADS=2", dir.path() / "default"), "PASSIVE");
  EXPECT_EQ(wait_policy_of_run("OMP_NUM_THREADS=2 OMP_WAIT_POLICY=active", dir.path() / "active"),
            "active");
}

}  // namespace
}  // namespace macromd
