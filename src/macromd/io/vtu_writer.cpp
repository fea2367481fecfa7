#include "macromd/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"

namespace macromd {
namespace {

constexpr const char* kByteOrder =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

// The raw appended block: offsets count from its first byte, each array is a UInt64 byte count
// (header_type="UInt64") followed by the values in this machine's byte order.
class AppendedData {
 public:
  template <class T>
  [[nodiscard]] std::uint64_t add(const std::vector<T>& values) {
    const std::uint64_t offset = bytes_.size();
    const std::uint64_t size = values.size() * sizeof(T);
    append(&size, sizeof size);
    append(values.data(), size);
    return offset;
  }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  if constexpr (std::is_same_v<T, std::int64_t>) return "Int64";
  if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
}

[[nodiscard]] std::string xml_escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

class VtuBuilder {
 public:
  // A numeric array of `components` values per tuple; `tuples` is written for field data, which
  // has no point count to take it from.
  template <class T>
  void array(std::string_view indent, std::string_view name, int components,
             const std::vector<T>& values, bool field_data = false,
             const std::vector<std::string>& component_names = {}) {
    fmt::format_to(put(), "{}<DataArray type=\"{}\" Name=\"{}\"", indent, vtk_type<T>(), name);
    if (components != 1) fmt::format_to(put(), " NumberOfComponents=\"{}\"", components);
    if (field_data)
      fmt::format_to(put(), " NumberOfTuples=\"{}\"",
                     values.size() / static_cast<std::size_t>(components));
    for (std::size_t k = 0; k < component_names.size(); ++k)
      fmt::format_to(put(), " ComponentName{}=\"{}\"", k, component_names[k]);
    fmt::format_to(put(), " format=\"appended\" offset=\"{}\"/>\n", data_.add(values));
  }

  void string_array(std::string_view indent, std::string_view name,
                    const std::vector<std::string>& values) {
    fmt::format_to(
        put(), "{}<Array type=\"String\" Name=\"{}\" NumberOfTuples=\"{}\" format=\"ascii\">\n{}  ",
        indent, name, values.size(), indent);
    bool first = true;
    for (const std::string& s : values) {
      for (const char c : s) {
        fmt::format_to(put(), "{}{}", first ? "" : " ",
                       static_cast<unsigned>(static_cast<unsigned char>(c)));
        first = false;
      }
      fmt::format_to(put(), "{}0", first ? "" : " ");
      first = false;
    }
    fmt::format_to(put(), "\n{}</Array>\n", indent);
  }

  void text(std::string_view s) { xml_.append(s); }
  [[nodiscard]] std::string finish() {
    xml_.append(std::string_view("  <AppendedData encoding=\"raw\">\n   _"));
    xml_.append(data_.bytes());
    xml_.append(std::string_view("\n  </AppendedData>\n</VTKFile>\n"));
    return fmt::to_string(xml_);
  }

 private:
  std::back_insert_iterator<fmt::memory_buffer> put() { return std::back_inserter(xml_); }
  fmt::memory_buffer xml_;
  AppendedData data_;
};

template <int D>
[[nodiscard]] std::array<double, 3> padded(const Vec<D>& v) {
  std::array<double, 3> out{};
  for (int d = 0; d < D; ++d) out[d] = v[d];
  return out;
}

}  // namespace

template <int D>
std::string format_vtu(const TrajectoryFrame<D>& frame) {
  const ColumnValues* position = frame.find(TrajectoryQuantity::kPosition);
  if (!position) throw std::invalid_argument("a VTU frame needs the position column");
  const std::size_t n = frame.n;
  VtuBuilder b;
  b.text(fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
      "byte_order=\"{}\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <FieldData>\n",
      kByteOrder));
  const std::string_view field = "      ";
  b.array(field, "TimeValue", 1, std::vector<double>{frame.time}, true);
  b.array(field, "step", 1, std::vector<std::int64_t>{frame.step}, true);
  const std::array<double, 3> lo = padded(frame.box.lo), hi = padded(frame.box.hi);
  b.array(field, "box_lo", 3, std::vector<double>(lo.begin(), lo.end()), true);
  b.array(field, "box_hi", 3, std::vector<double>(hi.begin(), hi.end()), true);
  std::vector<std::int32_t> periodic(3, 0);
  for (int d = 0; d < D; ++d) periodic[d] = frame.box.periodic(d) ? 1 : 0;
  b.array(field, "periodic", 3, periodic, true);
  b.string_array(field, "species_names", frame.species_names);
  b.string_array(field, "group_names", frame.group_names);
  b.text(
      fmt::format("    </FieldData>\n    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n      "
                  "<PointData>\n",
                  n, n));

  const std::string_view point = "        ";
  for (const ColumnValues& c : frame.columns) {
    const std::string_view name = column_name(c.quantity);
    switch (c.quantity) {
      case TrajectoryQuantity::kPosition:
        break;  // the points themselves
      case TrajectoryQuantity::kId:
        b.array(point, name, 1, c.integer);
        break;
      case TrajectoryQuantity::kSpecies:
      case TrajectoryQuantity::kGroup:
        b.array(point, name, 1, std::vector<std::int32_t>(c.integer.begin(), c.integer.end()));
        break;
      case TrajectoryQuantity::kVelocity:
      case TrajectoryQuantity::kForce:
        b.array(point, name, 3, three_components<D>(c));
        break;
      case TrajectoryQuantity::kVirial:
        if constexpr (D == 2) {
          b.array(point, name, 3, c.real, false, {"xx", "yy", "xy"});
        } else {
          // Ours: xx yy zz xy xz yz; VTK's symmetric tensors: xx yy zz xy yz xz.
          std::vector<double> vtk_order(c.real.size());
          for (std::size_t i = 0; i < n; ++i) {
            constexpr int kFrom[6] = {0, 1, 2, 3, 5, 4};
            for (int k = 0; k < 6; ++k) vtk_order[6 * i + k] = c.real[6 * i + kFrom[k]];
          }
          b.array(point, name, 6, vtk_order, false, {"xx", "yy", "zz", "xy", "yz", "xz"});
        }
        break;
      default:
        b.array(point, name, 1, c.real);
        break;
    }
  }
  b.text("      </PointData>\n      <Points>\n");
  b.array(point, "Points", 3, three_components<D>(*position));
  b.text("      </Points>\n      <Cells>\n");
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  b.array(point, "connectivity", 1, connectivity);
  b.array(point, "offsets", 1, offsets);
  b.array(point, "types", 1, std::vector<std::uint8_t>(n, 1));  // VTK_VERTEX
  b.text("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n");
  return b.finish();
}

void write_pvd_entries(StateWriter& out, const std::vector<PvdEntry>& entries) {
  out.tag("pvd");
  out.put<std::uint64_t>(entries.size());
  for (const PvdEntry& e : entries) {
    out.put(e.time);
    out.put(e.step);
    out.put_string(e.file);
  }
}

std::vector<PvdEntry> read_pvd_entries(StateReader& in) {
  in.expect("pvd");
  const auto count = in.get<std::uint64_t>();
  std::vector<PvdEntry> entries;
  for (std::uint64_t k = 0; k < count; ++k) {
    PvdEntry e;
    e.time = in.get<double>();
    e.step = in.get<std::int64_t>();
    e.file = in.get_string();
    entries.push_back(std::move(e));
  }
  return entries;
}

std::string format_pvd(const std::vector<PvdEntry>& entries) {
  fmt::memory_buffer out;
  const auto put = std::back_inserter(out);
  fmt::format_to(put,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                 "byte_order=\"{}\">\n  <Collection>\n",
                 kByteOrder);
  for (const PvdEntry& e : entries)
    fmt::format_to(put, "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                   e.time, xml_escape(e.file));
  fmt::format_to(put, "  </Collection>\n</VTKFile>\n");
  return fmt::to_string(out);
}

std::string vtu_frame_name(std::int64_t step) { return fmt::format("frame_{:06d}.vtu", step); }

template <int D>
VtuTrajectory<D>::VtuTrajectory(std::int64_t interval, std::string pvd_path, std::string frame_dir,
                                std::string frame_dir_in_pvd,
                                const std::vector<TrajectoryQuantity>& columns)
    : Observer<D>(interval),
      quantities_(with_required({TrajectoryQuantity::kPosition}, columns)),
      needs_state_(macromd::needs_state(quantities_)),
      pvd_path_(std::move(pvd_path)),
      frame_dir_(std::move(frame_dir)),
      frame_dir_in_pvd_(std::move(frame_dir_in_pvd)) {
  std::error_code ec;
  std::filesystem::create_directories(frame_dir_, ec);
  if (ec) throw RunError(fmt::format("cannot create folder {}: {}", frame_dir_, ec.message()));
}

template <int D>
void VtuTrajectory<D>::observe(const System<D>& system, const StepInfo<D>& info) {
  const std::string name = vtu_frame_name(system.step);
  write_file_atomically((std::filesystem::path(frame_dir_) / name).string(),
                        format_vtu(gather_frame(system, info, quantities_)));
  PvdEntry entry{system.time, system.step,
                 (std::filesystem::path(frame_dir_in_pvd_) / name).generic_string()};
  // The same step seen twice (a stage of zero steps) rewrote its file: list it once.
  if (!entries_.empty() && entries_.back().step == entry.step)
    entries_.back() = std::move(entry);
  else
    entries_.push_back(std::move(entry));
  write_file_atomically(pvd_path_, format_pvd(entries_));
}

template <int D>
void VtuTrajectory<D>::finish(const System<D>&) {
  write_file_atomically(pvd_path_, format_pvd(entries_));
}

template std::string format_vtu(const TrajectoryFrame<2>&);
template std::string format_vtu(const TrajectoryFrame<3>&);
template class VtuTrajectory<2>;
template class VtuTrajectory<3>;

}  // namespace macromd
