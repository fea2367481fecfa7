#include "macromd/io/field_vti.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstdint>
#include <iterator>
#include <vector>

namespace macromd {
namespace {

constexpr const char* kByteOrder =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

class Appended {
 public:
  template <class T>
  std::uint64_t add(const std::vector<T>& values) {
    const std::uint64_t offset = bytes_.size();
    const std::uint64_t size = values.size() * sizeof(T);
    bytes_.append(reinterpret_cast<const char*>(&size), sizeof size);
    bytes_.append(reinterpret_cast<const char*>(values.data()), size);
    return offset;
  }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

}  // namespace

std::string format_field_vti(const FieldWindow& w) {
  const FieldGrid& g = w.grid;
  const int dim = g.dimension;
  const std::int64_t nz = dim == 3 ? g.cells[2] : 0;
  const double spacing_z = dim == 3 ? g.cell_size[2] : 1.0;
  const double origin_z = dim == 3 ? g.lo[2] : 0.0;
  Appended data;
  fmt::memory_buffer out;
  const auto put = std::back_inserter(out);
  fmt::format_to(put,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
                 "byte_order=\"{}\" header_type=\"UInt64\">\n",
                 kByteOrder);
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", g.cells[0], g.cells[1], nz);
  fmt::format_to(put, "  <ImageData WholeExtent=\"{}\" Origin=\"{} {} {}\" Spacing=\"{} {} {}\">\n",
                 extent, g.lo[0], g.lo[1], origin_z, g.cell_size[0], g.cell_size[1], spacing_z);
  fmt::format_to(put, "    <FieldData>\n");
  fmt::format_to(put,
                 "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
                 "format=\"appended\" offset=\"{}\"/>\n",
                 data.add(std::vector<double>{w.time}));
  fmt::format_to(put,
                 "      <DataArray type=\"Int64\" Name=\"step\" NumberOfTuples=\"1\" "
                 "format=\"appended\" offset=\"{}\"/>\n",
                 data.add(std::vector<std::int64_t>{w.step}));
  fmt::format_to(put, "    </FieldData>\n    <Piece Extent=\"{}\">\n      <CellData>\n", extent);

  const std::size_t n = w.table.rows;
  for (const auto& c : w.table.columns) {
    if (c.name == "samples") {
      std::vector<std::int64_t> counts(n);
      for (std::size_t b = 0; b < n; ++b) counts[b] = static_cast<std::int64_t>(c.values[b]);
      fmt::format_to(put,
                     "        <DataArray type=\"Int64\" Name=\"samples\" format=\"appended\" "
                     "offset=\"{}\"/>\n",
                     data.add(counts));
    } else if (c.name == "valid") {
      std::vector<std::uint8_t> flags(n);
      for (std::size_t b = 0; b < n; ++b) flags[b] = c.values[b] != 0.0 ? 1 : 0;
      fmt::format_to(put,
                     "        <DataArray type=\"UInt8\" Name=\"valid\" format=\"appended\" "
                     "offset=\"{}\"/>\n",
                     data.add(flags));
    } else {
      fmt::format_to(put,
                     "        <DataArray type=\"Float64\" Name=\"{}\" format=\"appended\" "
                     "offset=\"{}\"/>\n",
                     c.name, data.add(c.values));
    }
  }
  if (const FieldColumn* vx = w.table.find("velocity_x")) {
    const FieldColumn* vy = w.table.find("velocity_y");
    const FieldColumn* vz = w.table.find("velocity_z");
    std::vector<double> v(3 * n, 0.0);
    for (std::size_t b = 0; b < n; ++b) {
      v[3 * b] = vx->values[b];
      v[3 * b + 1] = vy->values[b];
      if (vz) v[3 * b + 2] = vz->values[b];
    }
    fmt::format_to(put,
                   "        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
                   "format=\"appended\" offset=\"{}\"/>\n",
                   data.add(v));
  }
  fmt::format_to(put, "      </CellData>\n    </Piece>\n  </ImageData>\n");
  fmt::format_to(put, "  <AppendedData encoding=\"raw\">\n   _");
  std::string text = fmt::to_string(out);
  text += data.bytes();
  text += "\n  </AppendedData>\n</VTKFile>\n";
  return text;
}

}  // namespace macromd
