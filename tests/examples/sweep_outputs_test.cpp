// What `macromd sweep` writes besides the field table (issue #15), checked against the runs'
// own files. summary.csv holds the final value of every probe next to the thermo columns, and
// needs no field output for it. Two runs of the cold sound-speed
// crystal with the pulse body at u = 0.01 and 0.02: a probe in the middle of the pulse body,
// which the waves from its edges (20 sigma away, at 9.5 sigma / tau) have not reached after
// 1 tau, still moves at u as a whole.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "examples/example_run.hpp"
#include "support/temp_dir.hpp"

namespace macromd::testing {
namespace {

// Cells of one CSV line; a quoted cell may hold commas (the swept vectors do).
std::vector<std::string> csv_cells(const std::string& text) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (const char c : text) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

// Rows of a CSV file by column name.
std::vector<std::map<std::string, std::string>> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = csv_cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < names.size() && c < cells.size(); ++c) row[names[c]] = cells[c];
    rows.push_back(row);
  }
  return rows;
}

TEST(SweepSummary, HoldsTheFinalValueOfEveryProbe) {
  TempDir tmp;
  const std::string out = (tmp.path() / "sweep").string();
  const std::string command = fmt::format(
      "sweep {}/examples/continuum-sound-speed.toml --out {} "
      "--set-list 'body.pulse.velocity=[0.01,0],[0.02,0]' --set stage.pulse.steps=200 "
      "--set 'output.trajectory=[]' "
      "--set 'output.probe=[{{name=\"centre\", every=10, samples=10, points=[[120.0,9.64]], "
      "radius=3.0, fields=[\"velocity\"]}}]'",
      MACROMD_SOURCE_DIR, out);
  const Result result = run_macromd(command);
  ASSERT_EQ(result.status, 0) << command << "\n" << result.output;

  std::ifstream in(out + "/summary.csv");
  ASSERT_TRUE(in) << result.output;
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = csv_cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    ASSERT_EQ(cells.size(), names.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < names.size(); ++c) row[names[c]] = cells[c];
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 2u);
  const double speeds[] = {0.01, 0.02};
  for (std::size_t r = 0; r < 2; ++r) {
    const auto& row = rows[r];
    ASSERT_TRUE(row.count("probe.centre.p0.velocity_x")) << line;
    // The probe's last window ends with the run, at step 200, as the thermo row does.
    EXPECT_EQ(std::stoi(row.at("probe.centre.step")), 200);
    EXPECT_EQ(std::stoi(row.at("step")), 200);
    EXPECT_GT(std::stoi(row.at("probe.centre.p0.samples")), 100);
    const double vx = std::stod(row.at("probe.centre.p0.velocity_x"));
    std::printf("pulse %.2f: probe velocity_x %.6g\n", speeds[r], vx);
    EXPECT_NEAR(vx, speeds[r], 1e-9);
    // The box is 20 rows high to 6 digits: the small strain that leaves sets the rows moving
    // along y by a few 1e-6.
    EXPECT_NEAR(std::stod(row.at("probe.centre.p0.velocity_y")), 0.0, 1e-4);
  }
}

// A declared series' `curves` with --replicas: each value's curve is the mean of its replicas'
// curves (each divided by its divisor), and curves.csv holds the L2 difference of those means,
// as computed here from the replicas' own thermo.csv. The warm crystal (T = 0.1 at the start)
// with pulses of 0.1 and 0.2 sigma / tau; kinetic energy per particle, the second run's divided
// by 2; seeds 21 and 22 give different curves, so the mean is not either replica's. The second
// run lasts twice as long with thermo rows twice as far apart, and `curve_time_divisor` halves
// its time: row i of one is compared with row i of the other (the crystal shares its heat over
// the first tau, so the kinetic energy at t and at 2 t differ).
TEST(SweepCurves, AreTheMeanOfTheReplicasOnTheScaledTimeAndTheirL2IsTheMeans) {
  TempDir tmp;
  const auto scenario = tmp.path() / "warm-pulse.toml";
  {
    std::ifstream in(std::string(MACROMD_SOURCE_DIR) + "/examples/continuum-sound-speed.toml");
    std::ofstream out(scenario);
    out << in.rdbuf()
        << "\n[[sweep]]\nname = \"pulses\"\nx = [1.0, 2.0]\ncurves = [\"kinetic_energy\"]\n"
           "curve_divisor = [1.0, 2.0]\ncurve_time_divisor = [1.0, 2.0]\n[sweep.set]\n"
           "\"body.pulse.velocity\" = [[0.1, 0.0], [0.2, 0.0]]\n"
           "\"stage.pulse.steps\" = [200, 400]\n\"output.thermo\" = [20, 40]\n";
  }
  const std::string out = (tmp.path() / "sweep").string();
  std::string warm;
  for (const char* body : {"left", "pulse", "right"})
    warm += fmt::format(" --set body.{}.temperature=0.1", body);
  const std::string command =
      fmt::format("sweep {} --series pulses --replicas 2 --out {} --set 'output.trajectory=[]'{}",
                  scenario.string(), out, warm);
  const Result result = run_macromd(command);
  ASSERT_EQ(result.status, 0) << command << "\n" << result.output;

  // The replicas' curves, per value: value directories start with their index.
  std::vector<std::vector<std::vector<double>>> curves(2);  // value, replica, sample
  std::vector<double> times;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || (name[0] != '0' && name[0] != '1')) continue;
    const int value = name[0] - '0';
    for (int k = 0; k < 2; ++k) {
      const auto rows = csv_rows((entry.path() / fmt::format("rep{}", k) / "thermo.csv").string());
      ASSERT_EQ(rows.size(), 11u);
      std::vector<double> y;
      times.clear();
      for (const auto& row : rows) {
        y.push_back(std::stod(row.at("kinetic_energy")) / (value + 1.0));
        times.push_back(std::stod(row.at("time")));
      }
      curves[static_cast<std::size_t>(value)].push_back(y);
    }
  }
  ASSERT_EQ(curves[0].size(), 2u);
  ASSERT_EQ(curves[1].size(), 2u);
  double sum = 0.0, norm = 0.0, replica_gap = 0.0, first_only = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    first_only += std::pow(curves[0][0][i] - curves[1][0][i], 2);
    const double a = 0.5 * (curves[0][0][i] + curves[0][1][i]);
    const double b = 0.5 * (curves[1][0][i] + curves[1][1][i]);
    sum += (a - b) * (a - b);
    norm += b * b;
    replica_gap = std::max(replica_gap, std::abs(curves[1][0][i] - curves[1][1][i]));
  }
  const double l2 = std::sqrt(sum / static_cast<double>(times.size()));
  const double relative = l2 / std::sqrt(norm / static_cast<double>(times.size()));
  EXPECT_GT(replica_gap, 1e-4);  // the seeds differ: averaging them matters
  first_only = std::sqrt(first_only / static_cast<double>(times.size()));
  EXPECT_GT(std::abs(first_only - l2), 1e-6);  // the first replicas alone give another L2

  const auto table = csv_rows(out + "/curves.csv");
  ASSERT_EQ(table.size(), 1u);
  const auto& row = table.front();
  std::printf("curves.csv: L2 %s, relative %s; from the replicas %.10g, %.10g\n",
              row.at("l2").c_str(), row.at("relative_l2").c_str(), l2, relative);
  EXPECT_EQ(row.at("column"), "kinetic_energy");
  EXPECT_EQ(std::stoul(row.at("samples")), times.size());
  EXPECT_NEAR(std::stod(row.at("l2")), l2, 1e-12 * (1.0 + l2));
  EXPECT_NEAR(std::stod(row.at("relative_l2")), relative, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(out + "/curves.png"));
}

}  // namespace
}  // namespace macromd::testing
