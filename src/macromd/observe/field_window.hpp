#pragma once
// What a cell-averaged field output produces (docs/fields.md): named columns of per-bin values
// (FieldTable), the regular grid of cells over the box they belong to (FieldGrid), and one
// averaging window of them (FieldWindow). Dimension-free, so that writers (io/, render/) need no
// template parameter; a 2D grid has one cell along z.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/observe/overlays.hpp"

namespace macromd {

// Which groups of columns a field output writes; `fields = [...]` in the scenario.
struct FieldSelection {
  bool number_density = true;
  bool mass_density = true;
  bool fractions = true;  // fraction.<species>, one per species
  bool velocity = true;   // velocity_x, velocity_y[, velocity_z]
  bool temperature = true;
  bool pressure = true;  // pressure, then the tensor components
  bool pe_density = true;
};

struct FieldColumn {
  std::string name;
  std::vector<double> values;  // one per bin
};

// Columns `samples` and `valid` first, then the selected fields in the order of the CSV contract
// (docs/fields.md). Values of invalid bins are NaN.
struct FieldTable {
  std::size_t rows = 0;
  std::vector<FieldColumn> columns;

  // The column called `name`, or nullptr.
  [[nodiscard]] const FieldColumn* find(const std::string& name) const {
    for (const auto& c : columns)
      if (c.name == name) return &c;
    return nullptr;
  }
};

// Cells tiling the box exactly: along each axis round(L / requested size) cells (at least one),
// each L / cells long, so that the volume-weighted sum over cells is a sum over the whole box.
struct FieldGrid {
  int dimension = 2;
  std::array<double, 3> lo{}, hi{};
  std::array<double, 3> cell_size{1.0, 1.0, 1.0};
  std::array<std::int64_t, 3> cells{1, 1, 1};

  static FieldGrid over_box(int dimension, const std::vector<double>& lo,
                            const std::vector<double>& hi, const std::vector<double>& requested) {
    FieldGrid g;
    g.dimension = dimension;
    for (int a = 0; a < dimension; ++a) {
      g.lo[a] = lo[a];
      g.hi[a] = hi[a];
      const double length = hi[a] - lo[a];
      g.cells[a] = std::max<std::int64_t>(1, std::llround(length / requested[a]));
      g.cell_size[a] = length / static_cast<double>(g.cells[a]);
    }
    if (dimension == 2) g.hi[2] = g.lo[2] + 1.0;  // a 2D cell is an area: unit thickness
    return g;
  }
  [[nodiscard]] std::size_t size() const {
    return static_cast<std::size_t>(cells[0] * cells[1] * cells[2]);
  }
  // Area (2D) or volume (3D) of one cell.
  [[nodiscard]] double cell_volume() const {
    double v = 1.0;
    for (int a = 0; a < dimension; ++a) v *= cell_size[a];
    return v;
  }
  [[nodiscard]] double centre(int axis, std::int64_t index) const {
    return lo[axis] + (static_cast<double>(index) + 0.5) * cell_size[axis];
  }
  // Index of the cell holding coordinate x along `axis`, clamped to the grid (a particle on a
  // reflecting face at hi belongs to the last cell).
  [[nodiscard]] std::int64_t index(int axis, double x) const {
    const auto c = static_cast<std::int64_t>(std::floor((x - lo[axis]) / cell_size[axis]));
    return std::clamp<std::int64_t>(c, 0, cells[axis] - 1);
  }
  // Flat index: x fastest, then y, then z (the CSV and VTI order).
  [[nodiscard]] std::size_t flat(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(i + cells[0] * (j + cells[1] * k));
  }
};

struct FieldWindow {
  std::int64_t step = 0;  // last step of the window
  double time = 0.0;
  std::int64_t samples = 0;  // snapshots averaged
  std::int64_t min_samples = 0;
  FieldGrid grid;
  FieldTable table;
  Overlays overlays;  // walls and outlines at the window's last step, for the maps
};

}  // namespace macromd
