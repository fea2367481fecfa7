#pragma once
// Reading back the VTK files macromd writes (io/vtu_writer.hpp): a .pvd collection's frame
// files, and from each .vtu its field data, point data and points, from raw appended binary
// (UInt64 headers, this machine's byte order). Not a general VTK reader: inline or compressed
// data arrays are refused.
#include <string>
#include <vector>

namespace macromd {

struct VtuArray {
  std::string name;
  std::string type;  // Float64, Float32, Int64, Int32, UInt8, ...
  int components = 1;
  std::vector<double> values;  // tuples x components
};

struct VtuFrame {
  std::size_t n = 0;            // points
  std::vector<double> points;   // n x 3
  std::vector<VtuArray> field;  // <FieldData> numeric arrays (TimeValue, step, ...)
  std::vector<VtuArray> point;  // <PointData>
  [[nodiscard]] const VtuArray* find_field(const std::string& name) const;
  [[nodiscard]] const VtuArray* find_point(const std::string& name) const;
};

// The frame files listed by a .pvd (its DataSet `file` attributes, relative to the .pvd's
// folder), in order. InputError naming the file when it cannot be read or lists none.
[[nodiscard]] std::vector<std::string> read_pvd(const std::string& path);

// One .vtu file. InputError naming the file for what cannot be read: no appended data, an
// array not in the appended format, an offset or a size beyond the data, an unknown type.
[[nodiscard]] VtuFrame read_vtu(const std::string& path);

}  // namespace macromd
