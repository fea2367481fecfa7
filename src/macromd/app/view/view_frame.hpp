#pragma once
// One trajectory frame as the viewer sends it to the browser: positions and per-particle
// columns as flat typed arrays, whatever format the run wrote (extended XYZ, LAMMPS dump, VTU).
// Species and bodies are indices into the run's scenario lists; every other number is a Float32
// column, vectors split into components (velo -> velo_x, velo_y, velo_z) plus their magnitude.
#include <cstdint>
#include <string>
#include <vector>

namespace macromd::view {

struct ViewColumn {
  std::string name;
  std::vector<float> values;  // one per particle
};

struct ViewFrame {
  std::int64_t step = 0;
  double time = 0.0;
  std::size_t n = 0;
  std::vector<float> position;         // n x 3 (z = 0 in 2D)
  std::vector<std::uint32_t> id;       // n; 0..n-1 when the file has no ids
  std::vector<std::uint16_t> species;  // n, index into the scenario's species
  std::vector<std::uint16_t> body;     // n, index into the scenario's bodies; empty if unknown
  std::vector<ViewColumn> columns;

  // The binary packet of /api/frame (binary_packet.hpp): arrays "position", "id", "species",
  // "body" (if known), then "column:<name>" for each column.
  [[nodiscard]] std::string packet() const;
};

}  // namespace macromd::view
