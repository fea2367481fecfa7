#include "macromd/io/profile_csv.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iterator>

#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/io/field_csv.hpp"

namespace macromd {
namespace {

constexpr const char* kAxes[] = {"x", "y", "z"};

std::string spaced(const std::vector<double>& values) {
  std::string s;
  for (std::size_t a = 0; a < values.size(); ++a) s += fmt::format("{}{}", a ? " " : "", values[a]);
  return s;
}

// Counts (samples, valid) as integers, the rest in shortest round-trip form.
void put_value(fmt::memory_buffer& out, const FieldColumn& c, std::size_t row) {
  const double v = c.values[row];
  if (c.name == "samples" || c.name == "valid")
    fmt::format_to(std::back_inserter(out), ",{}", static_cast<std::int64_t>(v));
  else
    fmt::format_to(std::back_inserter(out), ",{}", v);
}

}  // namespace

std::string format_profile_csv(const ProfileWindow& w, const ProfileMeta& meta) {
  fmt::memory_buffer out;
  const auto put = std::back_inserter(out);
  fmt::format_to(put, "# macromd profile 1\n# dimension = {}\n# step = {}\n# time = {}\n",
                 w.dimension, w.step, w.time);
  fmt::format_to(put, "# samples = {}\n# start = {}\n# end = {}\n# bins = {}\n# width = {}\n",
                 w.samples, spaced(meta.start), spaced(meta.end), meta.bins, meta.width);
  fmt::format_to(put, "# min_samples = {}\ndistance", w.min_samples);
  for (int a = 0; a < w.dimension; ++a) fmt::format_to(put, ",{}", kAxes[a]);
  for (const auto& c : w.table.columns) fmt::format_to(put, ",{}", c.name);
  out.push_back('\n');
  for (std::size_t k = 0; k < w.table.rows; ++k) {
    fmt::format_to(put, "{}", w.distance[k]);
    for (const double x : w.position[k]) fmt::format_to(put, ",{}", x);
    for (const auto& c : w.table.columns) put_value(out, c, k);
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

void ProfileFiles::write(const ProfileWindow& window) {
  if (!made_) {
    std::error_code error;
    std::filesystem::create_directories(dir_, error);
    if (error) throw RunError(fmt::format("cannot create {}: {}", dir_, error.message()));
    made_ = true;
  }
  write_file_atomically(
      (std::filesystem::path(dir_) / (field_window_stem(window.step) + ".csv")).string(),
      format_profile_csv(window, meta_));
}

ProbeFile::ProbeFile(std::string path, int dimension, double radius, std::int64_t min_samples,
                     std::vector<std::vector<double>> points)
    : path_(std::move(path)) {
  header_ = fmt::format("# macromd probe 1\n# dimension = {}\n# radius = {}\n# min_samples = {}\n",
                        dimension, radius, min_samples);
  for (std::size_t k = 0; k < points.size(); ++k)
    header_ += fmt::format("# point.{} = {}\n", k, spaced(points[k]));
}

void ProbeFile::write(const ProbeWindow& w) {
  fmt::memory_buffer out;
  const auto put = std::back_inserter(out);
  if (!file_) {
    std::error_code error;
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), error);
    if (error)
      throw RunError(fmt::format("cannot create the folder of {}: {}", path_, error.message()));
    file_ = std::make_unique<PartFile>(path_);
  }
  if (file_->empty()) {  // not when a resumed run continues the file
    fmt::format_to(put, "{}step,time,samples", header_);
    for (std::size_t k = 0; k < w.table.rows; ++k)
      for (const auto& c : w.table.columns) fmt::format_to(put, ",p{}.{}", k, c.name);
    out.push_back('\n');
  }
  fmt::format_to(put, "{},{},{}", w.step, w.time, w.samples);
  for (std::size_t k = 0; k < w.table.rows; ++k)
    for (const auto& c : w.table.columns) put_value(out, c, k);
  out.push_back('\n');
  file_->append(std::string_view(out.data(), out.size()));
}

void ProbeFile::complete() {
  if (file_) file_->complete();
}

}  // namespace macromd
