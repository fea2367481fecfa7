// The files of a field output read back: the CSV by the contract's rules (metadata, header,
// rows; exact round trip of every number) and the VTI by VTK itself (/usr/bin/python3 with the
// Debian vtk module), which must see the same arrays.
#include "macromd/io/field_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "analysis/field_test_systems.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// A sink that keeps a copy of every window, beside the files.
class Keep final : public FieldSink {
 public:
  explicit Keep(std::vector<FieldWindow>* out) : out_(out) {}
  void write(const FieldWindow& w) override { out_->push_back(w); }

 private:
  std::vector<FieldWindow>* out_;
};

std::string run_python(const std::string& script) {
  const std::string command = "/usr/bin/python3 " + script + " 2>&1";
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  if (pipe) pclose(pipe);
  return out;
}

// Two species, a mixed warm system with some empty cells (NaN), 3 windows.
template <int D>
std::vector<FieldWindow> write_windows(const std::string& dir) {
  System<D> s;
  for (int d = 0; d < D; ++d) {
    s.box.lo[d] = -2.0;
    s.box.hi[d] = D == 2 ? 14.0 : 8.0;
    s.box.boundary[d] = Boundary::kPeriodic;
  }
  s.pairs = PairTable({Species{"a", 1.0, 1.0, 1.0}, Species{"b", 3.0, 1.0, 1.0}}, 2.5);
  testing::add_random_particles(s, D == 2 ? 120 : 200, 0.95, 7, 2);
  FieldAveragerSettings set;
  set.every = 2;
  set.samples = 2;
  set.min_samples = 4;
  set.cell_size.assign(D, 1.6);
  std::vector<FieldWindow> kept;
  std::vector<std::unique_ptr<FieldSink>> sinks;
  sinks.push_back(std::make_unique<FieldFiles>(dir, "maps"));
  sinks.push_back(std::make_unique<Keep>(&kept));
  auto run = testing::field_run(std::move(s), set, std::move(sinks));
  run.sim->setup();
  run.sim->run(12);
  run.sim->finish();
  return kept;
}

template <int D>
void expect_csv_round_trip() {
  testing::TempDir dir;
  const auto windows = write_windows<D>(dir.str());
  ASSERT_EQ(windows.size(), 3u);
  const FieldWindow& w = windows.back();
  const auto path = dir.path() / "fields" / "maps" / "window_000000012.csv";
  ASSERT_TRUE(fs::exists(path));
  const testing::CsvFile csv = testing::read_csv(path.string());
  EXPECT_TRUE(csv.meta.contains("macromd field 1"));
  EXPECT_EQ(csv.meta.at("dimension"), std::to_string(D));
  EXPECT_EQ(csv.meta.at("step"), "12");
  EXPECT_EQ(csv.meta.at("samples"), "2");
  EXPECT_EQ(csv.meta.at("min_samples"), "4");
  EXPECT_EQ(csv.meta.at("lo"), D == 2 ? "-2 -2" : "-2 -2 -2");
  EXPECT_EQ(csv.meta.at("cells"), D == 2 ? "10 10" : "6 6 6");  // 16 / 1.6 and 10 / 1.6
  ASSERT_EQ(csv.rows.size(), w.table.rows);
  EXPECT_EQ(csv.header[0], "x");
  EXPECT_EQ(csv.header[D], "samples");
  EXPECT_EQ(csv.header[D + 1], "valid");
  EXPECT_EQ(csv.header[D + 2], "number_density");
  // Cell centres, x fastest.
  EXPECT_DOUBLE_EQ(csv.column("x")[1], w.grid.centre(0, 1));
  EXPECT_DOUBLE_EQ(csv.column("y")[static_cast<std::size_t>(w.grid.cells[0])], w.grid.centre(1, 1));
  int invalid = 0;
  for (const auto& c : w.table.columns) {
    const auto read = csv.column(c.name);
    for (std::size_t b = 0; b < w.table.rows; ++b) {
      if (std::isnan(c.values[b])) {
        EXPECT_TRUE(std::isnan(read[b])) << c.name;
        ++invalid;
      } else {
        EXPECT_EQ(read[b], c.values[b]) << c.name << " row " << b;  // shortest round trip
      }
    }
  }
  EXPECT_GT(invalid, 0);  // some cells fall below min_samples: the nan path is exercised
}

TEST(FieldFiles, CsvReadsBackExactly2D) { expect_csv_round_trip<2>(); }
TEST(FieldFiles, CsvReadsBackExactly3D) { expect_csv_round_trip<3>(); }

template <int D>
void expect_vtk_reads_the_same() {
  testing::TempDir dir;
  const auto windows = write_windows<D>(dir.str());
  const FieldWindow& w = windows.back();
  const std::string script = dir.file("read.py");
  std::ofstream(script) << R"(import sys, math, vtk
from vtk.util.numpy_support import vtk_to_numpy
pvd = open(sys.argv[1]).read()
files = [line.split('file="')[1].split('"')[0] for line in pvd.splitlines() if 'file="' in line]
print("files", len(files))
r = vtk.vtkXMLImageDataReader()
r.SetFileName(sys.argv[2])
r.Update()
img = r.GetOutput()
print("cells", img.GetNumberOfCells())
print("dims", *img.GetDimensions())
print("origin", *img.GetOrigin())
print("spacing", *img.GetSpacing())
cd = img.GetCellData()
for i in range(cd.GetNumberOfArrays()):
    a = vtk_to_numpy(cd.GetArray(i)).reshape(-1)
    print("array", cd.GetArrayName(i), cd.GetArray(i).GetNumberOfComponents(),
          " ".join(repr(float(x)) for x in a))
fd = img.GetFieldData()
print("time", vtk_to_numpy(fd.GetArray("TimeValue"))[0])
)";
  const auto pvd = dir.path() / "fields" / "maps.pvd";
  const auto vti = dir.path() / "fields" / "maps" / "window_000000012.vti";
  const std::string out = run_python(script + " " + pvd.string() + " " + vti.string());
  std::istringstream in(out);
  std::string line;
  std::map<std::string, std::vector<double>> arrays;
  std::map<std::string, std::string> info;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "array") {
      std::string name, value;
      int components = 0;
      ls >> name >> components;
      std::vector<double> v;
      while (ls >> value) v.push_back(std::strtod(value.c_str(), nullptr));
      arrays[name] = v;
    } else {
      std::string rest;
      std::getline(ls, rest);
      info[key] = rest;
    }
  }
  ASSERT_EQ(info["files"], " 3") << out;
  EXPECT_EQ(info["cells"], " " + std::to_string(w.table.rows)) << out;
  EXPECT_EQ(info["origin"], D == 2 ? " -2.0 -2.0 0.0" : " -2.0 -2.0 -2.0") << out;
  for (const auto& c : w.table.columns) {
    ASSERT_TRUE(arrays.contains(c.name)) << c.name << "\n" << out;
    const auto& read = arrays[c.name];
    ASSERT_EQ(read.size(), w.table.rows) << c.name;
    for (std::size_t b = 0; b < w.table.rows; ++b) {
      if (std::isnan(c.values[b]))
        EXPECT_TRUE(std::isnan(read[b])) << c.name;
      else
        EXPECT_EQ(read[b], c.values[b]) << c.name << " cell " << b;
    }
  }
  ASSERT_TRUE(arrays.contains("velocity"));
  EXPECT_EQ(arrays["velocity"].size(), 3 * w.table.rows);
}

TEST(FieldFiles, VtkReadsTheSameArrays2D) { expect_vtk_reads_the_same<2>(); }
TEST(FieldFiles, VtkReadsTheSameArrays3D) { expect_vtk_reads_the_same<3>(); }

}  // namespace
}  // namespace macromd
