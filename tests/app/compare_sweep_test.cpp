// `macromd compare` through the real binary on run directories of synthetic field windows, and
// the parts of `macromd sweep` that need no field averager: value lists, refusals before any
// run, and the convergence table, plot and replica spread written from field windows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "macromd/app/sweep_command.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/field_csv_reader.hpp"
#include "support/field_grids.hpp"
#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;
using testing::make_field_grid;
using testing::run_macromd;

const testing::FieldFunction kWavy = [](const std::vector<double>& r) {
  return 0.8 + 0.1 * std::sin(r[0]) * std::cos(0.5 * r[1]);
};

FieldData wavy(double offset, std::int64_t step = 100, double time = 0.5) {
  return make_field_grid({0, 0}, {40, 20}, {20, 10},
                         {{"number_density", kWavy},
                          {"temperature", [offset](const auto& r) { return kWavy(r) + offset; }}},
                         step, time);
}

// The table holds one row for `field`, whose L1, L2 and Linf all equal `value`.
void expect_row(const std::string& csv, const std::string& field, int cells, double value) {
  std::istringstream in(testing::read_text(csv));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "field,cells,l1,l2,linf");
  std::replace(row.begin(), row.end(), ',', ' ');
  std::istringstream values(row);
  std::string name;
  int n = 0;
  double l1 = 0, l2 = 0, linf = 0;
  values >> name >> n >> l1 >> l2 >> linf;
  EXPECT_EQ(name, field);
  EXPECT_EQ(n, cells);
  EXPECT_NEAR(l1, value, 1e-14);
  EXPECT_NEAR(l2, value, 1e-14);
  EXPECT_NEAR(linf, value, 1e-14);
}

TEST(CompareCommand, ARunAgainstItselfIsExactlyZero) {
  testing::TempDir dir;
  testing::write_window(dir.path() / "a", wavy(0.0));
  const auto r = run_macromd("compare " + dir.file("a") + " " + dir.file("a") + " --csv " +
                             dir.file("table.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("temperature"), std::string::npos) << r.output;
  EXPECT_EQ(testing::read_text(dir.file("table.csv")),
            "field,cells,l1,l2,linf\nnumber_density,200,0,0,0\ntemperature,200,0,0,0\n");
}

TEST(CompareCommand, AShiftedFieldDiffersByTheShiftInTheChosenWindow) {
  testing::TempDir dir;
  testing::write_window(dir.path() / "a", wavy(0.0, 100, 0.5));
  testing::write_window(dir.path() / "a", wavy(0.0, 200, 1.0));
  testing::write_window(dir.path() / "b", wavy(0.25, 100, 0.5));
  testing::write_window(dir.path() / "b", wavy(2.0, 200, 1.0));
  const auto r = run_macromd("compare " + dir.file("a") + " " + dir.file("b") +
                             " --field temperature --time 0.6 --csv " + dir.file("t.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  // (x + 0.25) - x is 0.25 only to rounding.
  expect_row(dir.file("t.csv"), "temperature", 200, 0.25);
  // Default: the last window.
  ASSERT_EQ(run_macromd("compare " + dir.file("a") + " " + dir.file("b") +
                        " --field temperature --csv " + dir.file("last.csv"))
                .status,
            0);
  expect_row(dir.file("last.csv"), "temperature", 200, 2.0);
}

TEST(CompareCommand, BadInputIsRefusedWithStatusTwo) {
  testing::TempDir dir;
  testing::write_window(dir.path() / "a", wavy(0.0));
  testing::write_window(dir.path() / "three",
                        make_field_grid({0, 0, 0}, {4, 4, 4}, {2, 2, 2}, {{"temperature", kWavy}}));
  fs::create_directories(dir.path() / "empty");
  const std::string a = dir.file("a");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {a + " " + dir.file("three"), "cannot compare a 2D field"},
           {a + " " + a + " --field pressure", "has no field 'pressure'"},
           {a + " " + dir.file("empty"), "has no field output 'fields'"},
           {a + " " + a + " --name other", "its field outputs: fields"},
           {a + " " + dir.file("nosuch"), "is not a run directory"}}) {
    const auto r = run_macromd("compare " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
}

TEST(SweepCommand, SetListsSplitAtCommasOutsideBrackets) {
  const SetList l = parse_set_list("box.hi=[60, 40],[120,80],\"a,b\"");
  EXPECT_EQ(l.key, "box.hi");
  EXPECT_EQ(l.values, (std::vector<std::string>{"[60, 40]", "[120,80]", "\"a,b\""}));
  EXPECT_THROW((void)parse_set_list("box.hi"), InputError);
  EXPECT_THROW((void)parse_set_list("box.hi=1,,2"), InputError);
  EXPECT_EQ(sweep_entry_name(1, {l}), "1_box.hi=_120,80_");
  // Many zipped lists would make a name the file system refuses: the first list names it.
  std::vector<SetList> many;
  for (const char* key : {"body.base.shape.hi", "body.slab.shape.hi", "body.tool.shape.lo",
                          "body.tool.shape.hi", "body.tool.velocity"})
    many.push_back(parse_set_list(std::string(key) + "=[47.040000000000006,16.799999999999997]"));
  EXPECT_EQ(sweep_entry_name(0, many),
            "0_body.base.shape.hi=_47.040000000000006,16.799999999999997_");
  many.front() = parse_set_list("box.hi=[" + std::string(200, '1') + ",1]");
  EXPECT_EQ(sweep_entry_name(0, many).size(), 120u);
}

TEST(SweepCommand, ConvergenceTableAndPlotOfSuccessiveValues) {
  testing::TempDir dir;
  std::vector<std::string> values;
  const std::vector<double> offsets = {0.0, 0.5, 0.75};
  for (std::size_t i = 0; i < 3; ++i) {
    values.push_back(dir.file(fmt::format("{}_n", i)));
    testing::write_window(values.back(), wavy(offsets[i]));
  }
  const std::vector<ConvergenceRow> rows =
      write_sweep_results(dir.str(), values, {"10", "20", "40"}, {10, 20, 40}, 0, "fields", "n");
  ASSERT_EQ(rows.size(), 4u);  // two pairs x two fields
  EXPECT_EQ(rows[0].field, "number_density");
  EXPECT_EQ(rows[0].l2, 0.0);
  EXPECT_EQ(rows[1].field, "temperature");
  EXPECT_NEAR(rows[1].l2, 0.5, 1e-12);
  EXPECT_NEAR(rows[3].l2, 0.25, 1e-12);
  EXPECT_EQ(rows[3].from, "20");
  EXPECT_EQ(rows[3].x, 40.0);
  const std::string table = testing::read_text(dir.file("convergence.csv"));
  EXPECT_EQ(table.substr(0, table.find('\n')), "from,to,x,field,cells,l1,l2,linf");
  EXPECT_NE(table.find("20,40,40,temperature,200,0.25,0.25,0.25"), std::string::npos) << table;
  const std::string png = testing::read_text(dir.file("convergence.png"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(SweepCommand, ReplicaSpreadIsZeroForIdenticalReplicasAndNotOtherwise) {
  testing::TempDir dir;
  std::vector<std::string> values;
  for (int i = 0; i < 2; ++i) {
    values.push_back(dir.file(fmt::format("{}_v", i)));
    for (int k = 0; k < 3; ++k)
      testing::write_window(fs::path(values.back()) / fmt::format("rep{}", k),
                            wavy(i == 0 ? 0.0 : 0.1 * k));
  }
  (void)write_sweep_results(dir.str(), values, {"a", "b"}, {0, 1}, 3, "fields", "value");
  const FieldData same = read_field_csv(values[0] + "/fields/std/window_000000100.csv");
  const FieldData differ = read_field_csv(values[1] + "/fields/std/window_000000100.csv");
  const FieldData mean = read_field_csv(values[1] + "/fields/mean/window_000000100.csv");
  for (std::size_t k = 0; k < same.cell_count(); ++k) {
    EXPECT_EQ(same.column("temperature")[k], 0.0);
    EXPECT_NEAR(differ.column("temperature")[k], 0.1, 1e-12);  // offsets 0, 0.1, 0.2
    EXPECT_EQ(differ.column("number_density")[k], 0.0);
    EXPECT_NEAR(mean.column("temperature")[k],
                kWavy({mean.column("x")[k], mean.column("y")[k]}) + 0.1, 1e-12);
  }
  EXPECT_EQ(same.meta.at("replicas"), "3");
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = dir_.file("small.toml");
    std::ofstream(scenario_) << R"(
[simulation]
name = "small"
dimension = 2

[[stage]]
steps = 20

[box]
hi = [20.0, 20.0]

[[species]]
name = "a"

[[body]]
species = "a"
shape = { type = "disc", center = [10.0, 10.0], radius = 4.0 }
lattice = { type = "hex", spacing = 1.12 }
)";
  }
  testing::TempDir dir_;
  std::string scenario_;
};

TEST_F(SweepCli, RefusesBeforeAnyRun) {
  const std::string out = dir_.file("sweep");
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--set-list simulation.seed=1,2 --set-list simulation.timestep=0.001",
            "zipped lists must have the same length"},
           {"--set-list simulation.seed=1", "a sweep compares at least two"},
           {"--set-list simulation.seed=1,2 --replicas 1", "--replicas 1"},
           {"--set-list simulation.timestep=0.005,-1", "simulation.timestep"}}) {
    const auto r = run_macromd("sweep " + scenario_ + " --out " + out + " " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace macromd
