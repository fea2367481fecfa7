// Particle ids of imported bodies (docs/scenario.md, `import.keep_ids`): by default every body is
// numbered 1, 2, ... in body order whatever the file's ids (the file's ids only select atoms); with
// keep_ids the imported particles keep the file's ids and the particles of every other body are
// numbered from the largest kept id + 1, whatever the order of the bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "macromd/scenario/parse.hpp"
#include "macromd/setup/build_model.hpp"
#include "support/temp_dir.hpp"

namespace macromd {
namespace {

// Four atoms with sparse ids; two of them are selected by id below.
constexpr const char* kData = R"(sparse ids

4 atoms
1 atom types
0 20 xlo xhi
0 20 ylo yhi
-0.5 0.5 zlo zhi

Masses

1 1.0

Atoms # atomic

7 1 2.0 2.0 0.0
12 1 4.0 2.0 0.0
40 1 6.0 2.0 0.0
3 1 8.0 2.0 0.0
)";

// A shape body of 3 particles before the import (so that a numbering in body order would give it
// 1..3), then the imported body.
std::string scenario(const std::string& import_options) {
  return R"([simulation]
dimension = 2
[[stage]]
steps = 1
[box]
hi = [20.0, 20.0]
boundary = "reflecting"
[[species]]
name = "a"
[[body]]
name = "row"
species = "a"
shape = { type = "rectangle", lo = [2.0, 10.0], hi = [7.5, 10.5] }
lattice = { type = "square", spacing = 2.0 }
[[body]]
name = "imported"
import = { format = "lammps-data", file = "sparse.data", ids = [7, [12, 40]])" +
         import_options + R"( }
)";
}

// Body name -> the ids of its particles, ascending.
std::map<int, std::vector<std::int64_t>> ids_by_body(const std::string& options) {
  const testing::TempDir dir;
  std::ofstream(dir.file("sparse.data")) << kData;
  const Scenario s = parse_scenario(scenario(options), "ids.toml", dir.str());
  const Model<2> m = build_model<2>(s);
  std::map<int, std::vector<std::int64_t>> out;
  const auto& p = m.system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) out[p.group[i]].push_back(p.id[i]);
  for (auto& [body, ids] : out) std::sort(ids.begin(), ids.end());
  return out;
}

TEST(ImportIds, ByDefaultEveryBodyIsNumberedInBodyOrder) {
  const auto ids = ids_by_body("");
  EXPECT_EQ(ids.at(0), (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(ids.at(1), (std::vector<std::int64_t>{4, 5, 6}));  // the file's 7, 12, 40
}

TEST(ImportIds, KeptIdsAreTheFilesAndTheOtherBodiesStartAfterTheLargest) {
  const auto ids = ids_by_body(", keep_ids = true");
  EXPECT_EQ(ids.at(1), (std::vector<std::int64_t>{7, 12, 40}));  // id 3 is not selected
  EXPECT_EQ(ids.at(0), (std::vector<std::int64_t>{41, 42, 43}));
}

}  // namespace
}  // namespace macromd
