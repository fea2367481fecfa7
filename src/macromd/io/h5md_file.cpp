#include "macromd/io/h5md_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <string_view>

#include "macromd/core/error.hpp"
#include "macromd/io/hdf5_support.hpp"

namespace macromd {
namespace {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is kept as std::int64_t");

constexpr std::uint64_t kChunkBytes = 1u << 20;

[[nodiscard]] hid_t h5_type(H5mdFile::Type type) {
  switch (type) {
    case H5mdFile::Type::kInt32:
      return H5T_NATIVE_INT32;
    case H5mdFile::Type::kInt64:
      return H5T_NATIVE_INT64;
    case H5mdFile::Type::kFloat64:
      break;
  }
  return H5T_NATIVE_DOUBLE;
}

[[nodiscard]] std::uint64_t type_size(H5mdFile::Type type) {
  return type == H5mdFile::Type::kInt32 ? 4 : 8;
}

using hdf5::Handle;

[[nodiscard]] std::vector<hsize_t> to_hsize(const std::vector<std::uint64_t>& v) {
  return {v.begin(), v.end()};
}

}  // namespace

H5mdFile::H5mdFile(const std::string& path, std::string error_prefix)
    : error_prefix_(std::move(error_prefix)) {
  // Errors are reported through RunError, not printed by the library.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Handle create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_obj_track_times(create.get(), 0);  // the root group's, as for every object below
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, create.get(), H5P_DEFAULT);
  if (file_ < 0) fail("cannot create the file");
}

H5mdFile::H5mdFile(const std::string& path, std::string error_prefix, Existing)
    : error_prefix_(std::move(error_prefix)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) fail("cannot open the file to continue it");
}

int H5mdFile::reopen_series(const std::string& path, Type type,
                            std::vector<std::uint64_t> frame_shape, std::uint64_t frames) {
  Series s{-1, -1, -1, -1, type, frame_shape, frames};
  s.group = H5Gopen2(file_, path.c_str(), H5P_DEFAULT);
  if (s.group < 0) fail(fmt::format("cannot open group {}", path));
  series_.push_back(s);
  Series& added = series_.back();
  added.step = H5Dopen2(added.group, "step", H5P_DEFAULT);
  added.time = H5Dopen2(added.group, "time", H5P_DEFAULT);
  added.value = H5Dopen2(added.group, "value", H5P_DEFAULT);
  if (added.step < 0 || added.time < 0 || added.value < 0)
    fail(fmt::format("cannot open the datasets of {}", path));
  const hsize_t clock = frames;
  std::vector<hsize_t> extent = {frames};
  for (const std::uint64_t n : frame_shape) extent.push_back(n);
  for (const hid_t dataset : {added.step, added.time}) {
    const Handle space(H5Dget_space(dataset), H5Sclose);
    hsize_t now = 0;
    if (H5Sget_simple_extent_dims(space.get(), &now, nullptr) != 1 || now < clock)
      fail(fmt::format("{} holds fewer frames than at the checkpoint ({})", path, frames));
    if (H5Dset_extent(dataset, &clock) < 0) fail(fmt::format("cannot cut back {}", path));
  }
  if (H5Dset_extent(added.value, extent.data()) < 0) fail(fmt::format("cannot cut back {}", path));
  return static_cast<int>(series_.size() - 1);
}

H5mdFile::~H5mdFile() {
  for (const Series& s : series_)
    for (const hid_t id : {s.step, s.time, s.value}) H5Dclose(id);
  for (const Series& s : series_) H5Gclose(s.group);
  if (file_ >= 0) H5Fclose(file_);
  H5Eclear2(H5E_DEFAULT);
}

void H5mdFile::fail(const std::string& what) const {
  throw RunError(fmt::format("{}: {}: {}", error_prefix_, what, hdf5::reason()));
}

std::int64_t H5mdFile::open_object(const std::string& path) const {
  const hid_t id = H5Oopen(file_, path.c_str(), H5P_DEFAULT);
  if (id < 0) fail(fmt::format("cannot open {}", path));
  return id;
}

void H5mdFile::group(const std::string& path) {
  const Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(links.get(), 1);
  const Handle props(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(props.get(), 0);  // no clock in the file: same run, same bytes
  const Handle g(H5Gcreate2(file_, path.c_str(), links.get(), props.get(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail(fmt::format("cannot create group {}", path));
}

void H5mdFile::attribute(const std::string& object, const std::string& name,
                         std::span<const std::int32_t> values, bool scalar) {
  const Handle o(open_object(object), H5Oclose);
  const hsize_t n = values.size();
  const Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Handle a(
      H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_INT32, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!a.ok() || H5Awrite(a.get(), H5T_NATIVE_INT32, values.data()) < 0)
    fail(fmt::format("cannot write attribute {} of {}", name, object));
}

void H5mdFile::attribute(const std::string& object, const std::string& name,
                         std::span<const double> values) {
  const Handle o(open_object(object), H5Oclose);
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Handle a(
      H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!a.ok() || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
    fail(fmt::format("cannot write attribute {} of {}", name, object));
}

void H5mdFile::attribute(const std::string& object, const std::string& name,
                         const std::string& value) {
  const Handle o(open_object(object), H5Oclose);
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle a(
      H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!a.ok() || H5Awrite(a.get(), type.get(), value.c_str()) < 0)
    fail(fmt::format("cannot write attribute {} of {}", name, object));
}

void H5mdFile::attribute(const std::string& object, const std::string& name,
                         std::span<const std::string> values) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> packed(width * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    std::memcpy(packed.data() + k * width, values[k].data(), values[k].size());
  const Handle o(open_object(object), H5Oclose);
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), width);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  const hsize_t n = values.size();
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Handle a(
      H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!a.ok() || H5Awrite(a.get(), type.get(), packed.data()) < 0)
    fail(fmt::format("cannot write attribute {} of {}", name, object));
}

void H5mdFile::fixed(const std::string& path, Type type, std::size_t count, const void* data) {
  const hsize_t n = count;
  const Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  const Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(props.get(), 0);
  const Handle d(H5Dcreate2(file_, path.c_str(), h5_type(type), space.get(), H5P_DEFAULT,
                            props.get(), H5P_DEFAULT),
                 H5Dclose);
  if (!d.ok() ||
      (count > 0 && H5Dwrite(d.get(), h5_type(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    fail(fmt::format("cannot write {}", path));
}

int H5mdFile::series(const std::string& path, Type type, std::vector<std::uint64_t> frame_shape,
                     int compression) {
  group(path);
  Series s{-1, -1, -1, -1, type, frame_shape, 0};
  s.group = H5Gopen2(file_, path.c_str(), H5P_DEFAULT);
  if (s.group < 0) fail(fmt::format("cannot open group {}", path));
  series_.push_back(s);  // closed by the destructor from here on
  Series& added = series_.back();

  // step and time: [frames], extendible, chunked by 1024 frames.
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, clock_chunk = 1024;
  const Handle clock_space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  const Handle clock_props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(clock_props.get(), 1, &clock_chunk);
  H5Pset_obj_track_times(clock_props.get(), 0);
  added.step = H5Dcreate2(added.group, "step", H5T_NATIVE_INT64, clock_space.get(), H5P_DEFAULT,
                          clock_props.get(), H5P_DEFAULT);
  added.time = H5Dcreate2(added.group, "time", H5T_NATIVE_DOUBLE, clock_space.get(), H5P_DEFAULT,
                          clock_props.get(), H5P_DEFAULT);

  // value: [frames, frame_shape...]; a chunk is one frame of at most ~1 MiB, cut along the
  // particles (the first axis of frame_shape).
  std::vector<hsize_t> dims = {0}, max_dims = {H5S_UNLIMITED}, chunk = {1};
  std::uint64_t inner = type_size(type);
  for (std::size_t k = 1; k < frame_shape.size(); ++k) inner *= frame_shape[k];
  for (std::size_t k = 0; k < frame_shape.size(); ++k) {
    dims.push_back(frame_shape[k]);
    max_dims.push_back(frame_shape[k]);
    const std::uint64_t fit = std::max<std::uint64_t>(1, kChunkBytes / inner);
    chunk.push_back(std::max<hsize_t>(
        1, k == 0 ? std::min<std::uint64_t>(frame_shape[k], fit) : frame_shape[k]));
  }
  const Handle value_space(
      H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()), H5Sclose);
  const Handle value_props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(value_props.get(), static_cast<int>(chunk.size()), chunk.data());
  H5Pset_obj_track_times(value_props.get(), 0);
  if (compression > 0) {
    H5Pset_shuffle(value_props.get());
    H5Pset_deflate(value_props.get(), static_cast<unsigned>(compression));
  }
  added.value = H5Dcreate2(added.group, "value", h5_type(type), value_space.get(), H5P_DEFAULT,
                           value_props.get(), H5P_DEFAULT);
  if (added.step < 0 || added.time < 0 || added.value < 0)
    fail(fmt::format("cannot create the datasets of {}", path));
  return static_cast<int>(series_.size() - 1);
}

void H5mdFile::append(int index, std::int64_t step, double time, const void* values,
                      bool replace_last) {
  Series& s = series_[static_cast<std::size_t>(index)];
  const bool replace = replace_last && s.frames > 0;
  const hsize_t frame = replace ? s.frames - 1 : s.frames;
  // One frame into a dataset extended by one along time: select [frame, frame + 1) x everything.
  const auto put = [&](hid_t dataset, hid_t type, std::vector<hsize_t> shape, const void* data) {
    std::vector<hsize_t> extent = {frame + 1}, start = {frame}, count = {1};
    for (const hsize_t n : shape) {
      extent.push_back(n);
      start.push_back(0);
      count.push_back(n);
    }
    if (H5Dset_extent(dataset, extent.data()) < 0) return false;
    const Handle file_space(H5Dget_space(dataset), H5Sclose);
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr) < 0)
      return false;
    const Handle memory(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
                        H5Sclose);
    return H5Dwrite(dataset, type, memory.get(), file_space.get(), H5P_DEFAULT, data) >= 0;
  };
  if (!put(s.step, H5T_NATIVE_INT64, {}, &step) || !put(s.time, H5T_NATIVE_DOUBLE, {}, &time) ||
      !put(s.value, h5_type(s.type), to_hsize(s.frame_shape), values))
    fail(fmt::format("cannot append frame {} (step {})", frame, step));
  if (!replace) ++s.frames;
}

void H5mdFile::flush() {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail("cannot flush");
}

void H5mdFile::close() {
  for (Series& s : series_) {
    for (hid_t* id : {&s.step, &s.time, &s.value}) {
      H5Dclose(*id);
      *id = -1;
    }
    H5Gclose(s.group);
  }
  series_.clear();
  const hid_t file = file_;
  file_ = -1;
  if (H5Fclose(file) < 0) fail("cannot close");
}

}  // namespace macromd
