#pragma once
// Runs an example scenario of examples/ through the real `macromd` binary (at a reduced size,
// by --set overrides) and reads back what it wrote: thermo.csv as named columns, and the
// trajectory frames. Each example test then asserts a physical outcome of the run.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "macromd/io/extxyz.hpp"
#include "support/run_macromd.hpp"

namespace macromd::testing {

struct ExampleRun {
  std::string dir;
  std::map<std::string, std::vector<double>> thermo;  // column name -> values, in step order
  std::vector<XyzFrame> frames;                       // trajectory.extxyz, when written

  [[nodiscard]] const std::vector<double>& column(const std::string& name) const {
    const auto it = thermo.find(name);
    if (it == thermo.end()) throw std::runtime_error("thermo.csv has no column " + name);
    return it->second;
  }
  [[nodiscard]] double last(const std::string& name) const { return column(name).back(); }
};

inline std::map<std::string, std::vector<double>> read_thermo_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c)
      columns[names[c]].push_back(std::stod(cell));
  }
  return columns;
}

// One window of a field output (docs/fields.md): its columns by name, one value per cell
// (`nan` where the cell is not valid).
inline std::map<std::string, std::vector<double>> read_field_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  do std::getline(in, line);
  while (!line.empty() && line[0] == '#');
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(row, cell, ','); ++c)
      columns[names[c]].push_back(std::stod(cell));
  }
  return columns;
}

// Runs `examples/<name>.toml` with the given extra arguments into `out` (1 thread: ctest runs tests
// side by side). Fails the test, with the program's output, if the run does not succeed.
inline ExampleRun run_example(const std::string& name, const std::string& arguments,
                              const std::filesystem::path& out) {
  const std::string arguments_all =
      fmt::format("run {}/examples/{}.toml --out {} --force --quiet {}", MACROMD_SOURCE_DIR, name,
                  out.string(), arguments);
  const Result result = run_macromd(arguments_all);
  EXPECT_EQ(result.status, 0) << arguments_all << "\n" << result.output;
  ExampleRun run;
  run.dir = out.string();
  if (result.status != 0) return run;
  run.thermo = read_thermo_csv((out / "thermo.csv").string());
  if (std::filesystem::exists(out / "trajectory.extxyz"))
    run.frames = read_extxyz((out / "trajectory.extxyz").string());
  return run;
}

// Mean of a real column component over the particles whose `group` column is `group`.
inline double group_mean(const XyzFrame& frame, const std::string& group, const char* column,
                         int component) {
  const XyzColumn* groups = frame.find("group");
  const XyzColumn* values = frame.find(column);
  if (!groups || !values) throw std::runtime_error("frame lacks group or " + std::string(column));
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < frame.n; ++i)
    if (groups->text[i] == group) {
      sum += values->real[i * values->width + component];
      ++n;
    }
  if (n == 0) throw std::runtime_error("no particle of group " + group);
  return sum / static_cast<double>(n);
}

}  // namespace macromd::testing
