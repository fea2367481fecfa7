#include "macromd/io/h5md_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "macromd/core/error.hpp"
#include "macromd/io/hdf5_support.hpp"

namespace macromd {
namespace {

constexpr char kParticles[] = "particles/all";

using hdf5::Handle;

// Opens `path` read-only; errors go to the returned id (< 0), not to stderr.
hid_t open_quietly(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
}

// One open file and the reads the reader needs, each failure an InputError naming the file.
class Reading {
 public:
  explicit Reading(const std::string& path) : path_(path), file_(open_quietly(path), H5Fclose) {
    if (!file_.ok()) {
      const std::string why = hdf5::reason();
      throw InputError(fmt::format("{}: cannot open it as an HDF5 file ({}){}", path_, why,
                                   why.find("lock") != std::string::npos
                                       ? ": a run is writing it, and an H5MD file cannot be read "
                                         "while it is written (write extxyz to follow a live run)"
                                       : ""));
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}: {} ({})", path_, what, hdf5::reason()));
  }

  // Whether every component of `path` exists (H5Lexists needs the parents to exist).
  [[nodiscard]] bool has(const std::string& path) const {
    for (std::size_t at = path.find('/');; at = path.find('/', at + 1)) {
      const std::string prefix = path.substr(0, at);
      if (H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        return false;
      }
      if (at == std::string::npos) return true;
    }
  }

  [[nodiscard]] std::vector<hsize_t> dims(const std::string& dataset) const {
    const Handle d(H5Dopen2(file_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail(fmt::format("no dataset {}", dataset));
    const Handle space(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail(fmt::format("cannot read the shape of {}", dataset));
    std::vector<hsize_t> out(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), out.data(), nullptr);
    return out;
  }

  // Rows [first, first + rows) along the first axis of `dataset`, every other axis whole.
  template <typename T>
  [[nodiscard]] std::vector<T> rows(const std::string& dataset, hid_t type, hsize_t first,
                                    hsize_t count) const {
    const Handle d(H5Dopen2(file_.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail(fmt::format("no dataset {}", dataset));
    const Handle space(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1) fail(fmt::format("{} is not an array", dataset));
    std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
    if (first + count > shape[0])
      throw InputError(
          fmt::format("{}: {} has {} rows, not {}", path_, dataset, shape[0], first + count));
    std::vector<hsize_t> start(shape.size(), 0), extent = shape;
    start[0] = first;
    extent[0] = count;
    hsize_t total = 1;
    for (const hsize_t e : extent) total *= e;
    std::vector<T> out(total);
    if (total == 0) return out;
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, extent.data(),
                            nullptr) < 0)
      fail(fmt::format("cannot select rows of {}", dataset));
    const Handle memory(H5Screate_simple(rank, extent.data(), nullptr), H5Sclose);
    if (H5Dread(d.get(), type, memory.get(), space.get(), H5P_DEFAULT, out.data()) < 0)
      fail(fmt::format("cannot read {}", dataset));
    return out;
  }

  template <typename T>
  [[nodiscard]] std::vector<T> whole(const std::string& dataset, hid_t type) const {
    const std::vector<hsize_t> shape = dims(dataset);
    return shape.empty() ? std::vector<T>{} : rows<T>(dataset, type, 0, shape[0]);
  }

  [[nodiscard]] std::vector<std::string> strings(const std::string& object,
                                                 const std::string& name) const {
    const Handle a(
        H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    if (!a.ok()) fail(fmt::format("no attribute {} of {}", name, object));
    const Handle type(H5Aget_type(a.get()), H5Tclose);
    const Handle space(H5Aget_space(a.get()), H5Sclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
      fail(fmt::format("attribute {} of {} is not an array of fixed-length strings", name, object));
    const std::size_t width = H5Tget_size(type.get());
    const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<char> packed(width * n + 1, '\0');
    if (H5Aread(a.get(), type.get(), packed.data()) < 0)
      fail(fmt::format("cannot read attribute {} of {}", name, object));
    std::vector<std::string> out;
    for (std::size_t k = 0; k < n; ++k) {
      const char* s = packed.data() + k * width;
      out.emplace_back(s, strnlen(s, width));
    }
    return out;
  }

  [[nodiscard]] std::vector<double> doubles(const std::string& object,
                                            const std::string& name) const {
    const Handle a(
        H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    if (!a.ok()) fail(fmt::format("no attribute {} of {}", name, object));
    const Handle space(H5Aget_space(a.get()), H5Sclose);
    std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
    if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, out.data()) < 0)
      fail(fmt::format("cannot read attribute {} of {}", name, object));
    return out;
  }

  // The names of the links in group `group`, in name order.
  [[nodiscard]] std::vector<std::string> children(const std::string& group) const {
    const Handle g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(fmt::format("no group {}", group));
    H5G_info_t info{};
    if (H5Gget_info(g.get(), &info) < 0) fail(fmt::format("cannot list {}", group));
    std::vector<std::string> out;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      const ssize_t size =
          H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
      if (size < 0) fail(fmt::format("cannot list {}", group));
      std::string name(static_cast<std::size_t>(size) + 1, '\0');
      H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(),
                         H5P_DEFAULT);
      name.resize(static_cast<std::size_t>(size));
      out.push_back(std::move(name));
    }
    return out;
  }

 private:
  std::string path_;
  Handle file_;
};

std::string element(const std::string& name) { return std::string(kParticles) + "/" + name; }

}  // namespace

H5mdReader::H5mdReader(std::string path) : path_(std::move(path)) {
  const Reading f(path_);
  if (!f.has(element("position/value")) || !f.has(element("id/value")) ||
      !f.has(element("species")) || !f.has("parameters/macromd"))
    throw InputError(
        fmt::format("{}: not an H5MD trajectory of macromd (it needs {}/position, "
                    "id, species and parameters/macromd)",
                    path_, kParticles));
  const std::vector<hsize_t> position = f.dims(element("position/value"));
  if (position.size() != 3 || position[2] < 2 || position[2] > 3)
    throw InputError(
        fmt::format("{}: {}/position/value is not [frames, particles, 2 or 3]", path_, kParticles));
  dimension_ = static_cast<int>(position[2]);
  slots_ = static_cast<std::size_t>(position[1]);
  steps_ = f.whole<std::int64_t>(element("position/step"), H5T_NATIVE_INT64);
  times_ = f.whole<double>(element("position/time"), H5T_NATIVE_DOUBLE);
  // A frame counts when every part of it was written (a killed writer may leave one cut short).
  std::size_t frames =
      std::min({steps_.size(), times_.size(), static_cast<std::size_t>(position[0]),
                static_cast<std::size_t>(f.dims(element("id/value"))[0])});
  steps_.resize(frames);
  times_.resize(frames);
  species_ = f.whole<std::int32_t>(element("species"), H5T_NATIVE_INT32);
  if (species_.size() != slots_)
    throw InputError(
        fmt::format("{}: {} species for {} particles", path_, species_.size(), slots_));
  species_names_ = f.strings("parameters/macromd", "species_names");
  if (f.has(element("group"))) {
    groups_ = f.whole<std::int32_t>(element("group"), H5T_NATIVE_INT32);
    group_names_ = f.strings("parameters/macromd", "group_names");
  }
  box_lo_ = f.doubles("parameters/macromd", "box_lo");
  for (const std::string& name : f.children(kParticles))
    if (name != "position" && name != "id" && name != "box" && f.has(element(name + "/value")))
      series_.push_back(name);
}

H5mdFrame H5mdReader::read(std::size_t k) const {
  if (k >= steps_.size())
    throw InputError(fmt::format("{}: no frame {} ({} frames)", path_, k, steps_.size()));
  const Reading f(path_);
  H5mdFrame frame;
  frame.step = steps_[k];
  frame.time = times_[k];
  frame.id = f.rows<std::int64_t>(element("id/value"), H5T_NATIVE_INT64, k, 1);
  frame.position = f.rows<double>(element("position/value"), H5T_NATIVE_DOUBLE, k, 1);
  if (frame.id.size() != slots_ || frame.position.size() != slots_ * dimension_)
    throw InputError(fmt::format("{}: frame {} does not have {} particles", path_, k, slots_));
  if (f.has(element("box/edges/value"))) {
    const auto edges = f.rows<double>(element("box/edges/value"), H5T_NATIVE_DOUBLE, k, 1);
    if (edges.size() == static_cast<std::size_t>(dimension_ * dimension_))
      for (int d = 0; d < dimension_; ++d) frame.edges.push_back(edges[d * dimension_ + d]);
  }
  for (const std::string& name : series_) {
    const std::string value = element(name + "/value");
    const std::vector<hsize_t> shape = f.dims(value);
    if (shape.size() < 2 || shape[0] <= k || shape[1] != slots_) continue;  // not this frame's
    H5mdColumn c;
    c.name = name;
    c.width = shape.size() == 3 ? static_cast<int>(shape[2]) : 1;
    c.values = f.rows<double>(value, H5T_NATIVE_DOUBLE, k, 1);
    frame.columns.push_back(std::move(c));
  }
  return frame;
}

}  // namespace macromd
