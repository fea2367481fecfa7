// Every file in bad/ is a malformed scenario whose first line says where the error must be
// reported and what the message must contain:
//   # expect: <line>:<column>: <part of the message>      (column `*`: any)
// Each must fail with an InputError whose formatted text starts with `<file>:<line>:` and
// contains that part.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

const std::string kBad = std::string(MACROMD_TEST_DATA) + "/bad";

std::vector<std::string> bad_files() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(kBad)) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

struct Expectation {
  std::string line, column, message;
};

Expectation expectation_of(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string prefix = "# expect: ";
  EXPECT_EQ(first.rfind(prefix, 0), 0u) << path << " has no '# expect:' first line";
  const std::string rest = first.substr(std::min(first.size(), prefix.size()));
  const auto colon1 = rest.find(':');
  const auto colon2 = rest.find(':', colon1 + 1);
  EXPECT_NE(colon2, std::string::npos) << path;
  if (colon2 == std::string::npos) return {};
  return {rest.substr(0, colon1), rest.substr(colon1 + 1, colon2 - colon1 - 1),
          rest.substr(std::min(rest.size(), colon2 + 2))};
}

class BadScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScenario, FailsAtTheExpectedPositionWithTheExpectedMessage) {
  const std::string path = kBad + "/" + GetParam();
  const Expectation expected = expectation_of(path);
  ASSERT_FALSE(expected.message.empty()) << path;
  try {
    (void)load_scenario(path);
    FAIL() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string text = e.formatted();
    std::string start = path + ":" + expected.line + ":";
    if (expected.column != "*") start += expected.column + ":";
    EXPECT_EQ(text.rfind(start, 0), 0u) << "expected to start with " << start << "\n got " << text;
    EXPECT_NE(text.find(expected.message), std::string::npos)
        << "expected to contain " << expected.message << "\n got " << text;
  }
}

TEST(BadScenarios, ThereAreAtLeastForty) { EXPECT_GE(bad_files().size(), 40u); }

INSTANTIATE_TEST_SUITE_P(Files, BadScenario, ::testing::ValuesIn(bad_files()),
                         [](const auto& info) {
                           std::string name = info.param.substr(0, info.param.size() - 5);
                           std::replace_if(
                               name.begin(), name.end(),
                               [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
                               '_');
                           return name;
                         });

}  // namespace
}  // namespace macromd
