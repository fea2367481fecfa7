#include "macromd/app/view/trajectory_source.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "macromd/core/error.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/io/h5md_reader.hpp"
#include "macromd/io/lammps_dump_reader.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/io/vtu_reader.hpp"

namespace macromd::view {
namespace {

namespace fs = std::filesystem;

// Names in files have whitespace written as '_' (io/extxyz_trajectory.hpp).
std::string as_written(std::string name) {
  std::replace_if(
      name.begin(), name.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); },
      '_');
  return name;
}

template <typename Section>
std::uint16_t index_of(const std::string& name, const std::vector<Section>& known,
                       const std::string& file, const char* what) {
  for (std::size_t k = 0; k < known.size(); ++k)
    if (as_written(known[k].name) == name) return static_cast<std::uint16_t>(k);
  throw InputError(fmt::format("{}: {} '{}' is not in the run's scenario", file, what, name));
}

std::uint16_t checked_index(double k, std::size_t count, const std::string& file,
                            const char* what) {
  if (!(k >= 0 && k < static_cast<double>(count) && k == std::floor(k)))
    throw InputError(fmt::format("{}: {} index {} is not in the run's scenario ({} known)", file,
                                 what, k, count));
  return static_cast<std::uint16_t>(k);
}

// Adds a column of `width` components per particle: one column when width is 1, else one per
// component (name_x, name_y, name_z, then name_3 ...) and the magnitude |name|. A 2D run's
// 3-vectors (extended XYZ pads them with z = 0) keep only x and y.
void add_components(ViewFrame& f, const std::string& name, int width,
                    const std::vector<double>& values, int dimension = 3) {
  static const char* kAxis[] = {"x", "y", "z"};
  if (width == 1) {
    f.columns.push_back({name, std::vector<float>(values.begin(), values.end())});
    return;
  }
  std::vector<float> magnitude(f.n, 0.0f);
  const int shown = width == 3 ? std::min(3, dimension) : width;
  for (int c = 0; c < shown; ++c) {
    ViewColumn col{c < 3 ? fmt::format("{}_{}", name, kAxis[c]) : fmt::format("{}_{}", name, c),
                   std::vector<float>(f.n)};
    for (std::size_t i = 0; i < f.n; ++i) {
      const double v = values[i * width + c];
      col.values[i] = static_cast<float>(v);
      magnitude[i] += static_cast<float>(v * v);
    }
    f.columns.push_back(std::move(col));
  }
  for (float& m : magnitude) m = std::sqrt(m);
  f.columns.push_back({"|" + name + "|", std::move(magnitude)});
}

ViewFrame from_xyz(const XyzFrame& x, const Scenario& scenario, const std::string& file) {
  ViewFrame f;
  f.n = x.n;
  if (auto it = x.info.find("Step"); it != x.info.end()) f.step = std::atoll(it->second.c_str());
  if (auto it = x.info.find("Time"); it != x.info.end()) f.time = std::atof(it->second.c_str());
  const XyzColumn* pos = x.find("pos");
  if (pos == nullptr || pos->type != 'R' || pos->width != 3)
    throw InputError(fmt::format("{}: a frame without positions (pos:R:3)", file));
  f.position.assign(pos->real.begin(), pos->real.end());
  const XyzColumn* names = x.find("type_name");
  if (names == nullptr) names = x.find("species");
  f.species.assign(f.n, 0);
  if (names != nullptr && names->type == 'S')
    for (std::size_t i = 0; i < f.n; ++i)
      f.species[i] = index_of(names->text[i], scenario.species, file, "species");
  if (const XyzColumn* g = x.find("group"); g != nullptr && g->type == 'S') {
    f.body.resize(f.n);
    for (std::size_t i = 0; i < f.n; ++i)
      f.body[i] = index_of(g->text[i], scenario.bodies, file, "body");
  }
  for (const XyzColumn& c : x.columns) {
    if (c.name == "id" && c.type == 'I') {
      f.id.assign(c.integer.begin(), c.integer.end());
    } else if (c.type == 'R' && c.name != "pos") {
      add_components(f, c.name == "velo" ? "velocity" : c.name, c.width, c.real,
                     scenario.simulation.dimension);
    } else if ((c.type == 'I' || c.type == 'L') && c.width == 1) {
      add_components(f, c.name, 1, std::vector<double>(c.integer.begin(), c.integer.end()));
    }
  }
  return f;
}

ViewFrame from_dump(const DumpFrame& d, const Scenario& scenario, const std::string& file) {
  ViewFrame f;
  f.n = d.n;
  f.step = d.step;
  f.time = static_cast<double>(d.step) * scenario.simulation.timestep;
  for (const char* axis : {"x", "y", "z"})
    if (d.column(axis) < 0)
      throw InputError(fmt::format("{}: the dump has no {} column", file, axis));
  f.position.resize(3 * f.n);
  for (std::size_t i = 0; i < f.n; ++i)
    for (int a = 0; a < 3; ++a)
      f.position[3 * i + a] = static_cast<float>(d.at(i, d.column(std::string(1, "xyz"[a]))));
  f.species.assign(f.n, 0);
  // LAMMPS numbers types and groups from 1 (io/lammps_dump.hpp).
  if (const int c = d.column("type"); c >= 0)
    for (std::size_t i = 0; i < f.n; ++i)
      f.species[i] = checked_index(d.at(i, c) - 1, scenario.species.size(), file, "species");
  if (const int c = d.column("group"); c >= 0) {
    f.body.resize(f.n);
    for (std::size_t i = 0; i < f.n; ++i)
      f.body[i] = checked_index(d.at(i, c) - 1, scenario.bodies.size(), file, "body");
  }
  if (const int c = d.column("id"); c >= 0) {
    f.id.resize(f.n);
    for (std::size_t i = 0; i < f.n; ++i) f.id[i] = static_cast<std::uint32_t>(d.at(i, c));
  }
  for (std::size_t c = 0; c < d.columns.size(); ++c) {
    const std::string& name = d.columns[c];
    if (name == "x" || name == "y" || name == "z" || name == "id" || name == "type" ||
        name == "group")
      continue;
    ViewColumn col{name, std::vector<float>(f.n)};
    for (std::size_t i = 0; i < f.n; ++i)
      col.values[i] = static_cast<float>(d.at(i, static_cast<int>(c)));
    f.columns.push_back(std::move(col));
  }
  return f;
}

ViewFrame from_vtu(const VtuFrame& v, const Scenario& scenario, const std::string& file) {
  ViewFrame f;
  f.n = v.n;
  if (const VtuArray* a = v.find_field("step"); a && !a->values.empty())
    f.step = static_cast<std::int64_t>(a->values[0]);
  if (const VtuArray* a = v.find_field("TimeValue"); a && !a->values.empty()) f.time = a->values[0];
  f.position.assign(v.points.begin(), v.points.end());
  f.species.assign(f.n, 0);
  for (const VtuArray& a : v.point) {
    if (a.components == 1 && a.name == "species") {
      for (std::size_t i = 0; i < f.n; ++i)
        f.species[i] = checked_index(a.values[i], scenario.species.size(), file, "species");
    } else if (a.components == 1 && a.name == "group") {
      f.body.resize(f.n);
      for (std::size_t i = 0; i < f.n; ++i)
        f.body[i] = checked_index(a.values[i], scenario.bodies.size(), file, "body");
    } else if (a.components == 1 && a.name == "id") {
      f.id.assign(a.values.begin(), a.values.end());
    } else {
      add_components(f, a.name, a.components, a.values, scenario.simulation.dimension);
    }
  }
  return f;
}

void finish_frame(ViewFrame& f, const std::string& file) {
  if (f.position.size() != 3 * f.n)
    throw InputError(fmt::format("{}: positions do not match the particle count", file));
  if (f.id.size() != f.n) {
    f.id.resize(f.n);
    for (std::size_t i = 0; i < f.n; ++i) f.id[i] = static_cast<std::uint32_t>(i);
  }
  for (const ViewColumn& c : f.columns)
    if (c.values.size() != f.n)
      throw InputError(
          fmt::format("{}: column {} does not match the particle count", file, c.name));
}

// The value of `key=` in an extended XYZ comment line, or `fallback`.
double info_value(std::string_view comment, std::string_view key, double fallback) {
  for (std::size_t at = comment.find(key); at != std::string_view::npos;
       at = comment.find(key, at + 1)) {
    if (at > 0 && !std::isspace(static_cast<unsigned char>(comment[at - 1]))) continue;
    if (at + key.size() >= comment.size() || comment[at + key.size()] != '=') continue;
    const std::string rest(comment.substr(at + key.size() + 1, 40));
    char* end = nullptr;
    const double v = std::strtod(rest.c_str() + (rest[0] == '"' ? 1 : 0), &end);
    return end == rest.c_str() ? fallback : v;
  }
  return fallback;
}

// The file that holds the trajectory now: the finished file, else its .part while the run writes.
fs::path current_file(const fs::path& finished) {
  if (fs::exists(finished)) return finished;
  return finished.string() + ".part";
}

class ExtxyzSource final : public TrajectorySource {
 public:
  ExtxyzSource(fs::path run, fs::path finished, const Scenario& scenario)
      : run_(std::move(run)), finished_(std::move(finished)), scenario_(scenario) {}

  void refresh() override {
    const fs::path path = current_file(finished_);
    std::ifstream in(path, std::ios::binary);
    if (!in) return;
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::uint64_t>(in.tellg());
    if (size <= scanned_) return;
    in.seekg(static_cast<std::streamoff>(scanned_));
    std::string text(size - scanned_, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    // Frames: a count line, a comment line and `count` atom lines; only whole frames count.
    std::size_t at = 0;
    while (at < text.size()) {
      const std::size_t count_end = text.find('\n', at);
      if (count_end == std::string::npos) break;
      const std::string count_line = text.substr(at, count_end - at);
      if (count_line.find_first_not_of(" \t\r") == std::string::npos) break;  // end blank lines
      char* end = nullptr;
      const long long n = std::strtoll(count_line.c_str(), &end, 10);
      if (end == count_line.c_str() || n < 0) {
        bad_tail_ = fmt::format("{}: frame {} does not start with an atom count", path.string(),
                                entries_.size() + 1);
        break;
      }
      const std::size_t comment_end = text.find('\n', count_end + 1);
      if (comment_end == std::string::npos) break;
      std::size_t line_end = comment_end;
      bool whole = true;
      for (long long k = 0; k < n && whole; ++k) {
        line_end = text.find('\n', line_end + 1);
        whole = line_end != std::string::npos;
      }
      if (!whole) break;
      const std::string_view comment(text.data() + count_end + 1, comment_end - count_end - 1);
      entries_.push_back({static_cast<std::int64_t>(info_value(comment, "Step", 0)),
                          info_value(comment, "Time", 0.0)});
      offsets_.push_back(scanned_ + at);
      at = line_end + 1;
      offsets_end_ = scanned_ + at;
    }
    scanned_ += at;
  }

  const std::vector<FrameEntry>& frames() const override { return entries_; }

  ViewFrame read(std::size_t k) override {
    const fs::path path = current_file(finished_);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("cannot open {}", path.string()));
    const std::uint64_t begin = offsets_.at(k);
    const std::uint64_t end = k + 1 < offsets_.size() ? offsets_[k + 1] : offsets_end_;
    std::string text(end - begin, '\0');
    in.seekg(static_cast<std::streamoff>(begin));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (static_cast<std::uint64_t>(in.gcount()) != text.size())
      throw InputError(fmt::format("{}: the file is shorter than when it was indexed (frame {})",
                                   path.string(), k));
    const std::string name = fmt::format("{} (frame {})", path.filename().string(), k);
    std::vector<XyzFrame> frames = read_extxyz_text(std::move(text), name);
    if (frames.size() != 1) throw InputError(fmt::format("{}: not one frame", name));
    ViewFrame f = from_xyz(frames.front(), scenario_, name);
    finish_frame(f, name);
    return f;
  }

  std::string format() const override { return "extxyz"; }
  std::string file() const override { return fs::relative(current_file(finished_), run_).string(); }

 private:
  fs::path run_, finished_;
  const Scenario& scenario_;
  std::vector<FrameEntry> entries_;
  std::vector<std::uint64_t> offsets_;
  std::uint64_t offsets_end_ = 0, scanned_ = 0;
  std::string bad_tail_;
};

class DumpSource final : public TrajectorySource {
 public:
  DumpSource(fs::path run, fs::path finished, const Scenario& scenario)
      : run_(std::move(run)), finished_(std::move(finished)), scenario_(scenario) {}

  void refresh() override {
    const fs::path path = current_file(finished_);
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec || size == size_) return;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    std::string all = std::move(text).str();
    // A .part may end inside a frame: keep the frames whose next frame has begun.
    const bool finished = path == finished_;
    if (!finished) {
      const std::size_t last = all.rfind("ITEM: TIMESTEP");
      all.resize(last == std::string::npos ? 0 : last);
    }
    const fs::path cut = fs::temp_directory_path() / fmt::format("macromd-view-{}.dump", getpid());
    std::ofstream(cut, std::ios::binary) << all;
    try {
      std::vector<DumpFrame> frames = read_lammps_dump(cut.string());
      fs::remove(cut, ec);
      frames_.clear();
      entries_.clear();
      for (const DumpFrame& d : frames) {
        entries_.push_back({d.step, static_cast<double>(d.step) * scenario_.simulation.timestep});
        frames_.push_back(d);
      }
      size_ = size;
    } catch (...) {
      fs::remove(cut, ec);
      throw;
    }
  }
  const std::vector<FrameEntry>& frames() const override { return entries_; }
  ViewFrame read(std::size_t k) override {
    ViewFrame f = from_dump(frames_.at(k), scenario_, file());
    finish_frame(f, file());
    return f;
  }
  std::string format() const override { return "lammps-dump"; }
  std::string file() const override { return fs::relative(current_file(finished_), run_).string(); }

 private:
  fs::path run_, finished_;
  const Scenario& scenario_;
  std::uintmax_t size_ = static_cast<std::uintmax_t>(-1);
  std::vector<DumpFrame> frames_;
  std::vector<FrameEntry> entries_;
};

class VtuSource final : public TrajectorySource {
 public:
  VtuSource(fs::path run, fs::path pvd, const Scenario& scenario)
      : run_(std::move(run)), pvd_(std::move(pvd)), scenario_(scenario) {}

  void refresh() override {
    std::error_code ec;
    const auto time = fs::last_write_time(pvd_, ec);
    if (ec || time == seen_) return;
    files_ = read_pvd(pvd_.string());
    seen_ = time;
    entries_.clear();
    // Step and time are in each .vtu's field data; the .pvd order is the run's order.
    for (std::size_t k = 0; k < files_.size(); ++k)
      entries_.push_back({static_cast<int64_t>(k), 0});
    steps_known_ = 0;
  }
  const std::vector<FrameEntry>& frames() const override { return entries_; }
  ViewFrame read(std::size_t k) override {
    ViewFrame f = from_vtu(read_vtu(files_.at(k)), scenario_, files_[k]);
    finish_frame(f, files_[k]);
    entries_[k] = {f.step, f.time};
    return f;
  }
  std::string format() const override { return "vtu"; }
  std::string file() const override { return fs::relative(pvd_, run_).string(); }

 private:
  fs::path run_, pvd_;
  const Scenario& scenario_;
  fs::file_time_type seen_{};
  std::vector<std::string> files_;
  std::vector<FrameEntry> entries_;
  std::size_t steps_known_ = 0;
};

// An H5MD file (io/h5md_reader.hpp): re-indexed when it changes; a frame read on demand. Slots
// of particles lost before a frame (id -1) are left out of it.
class H5mdSource final : public TrajectorySource {
 public:
  H5mdSource(fs::path run, fs::path finished, const Scenario& scenario)
      : run_(std::move(run)), finished_(std::move(finished)), scenario_(scenario) {}

  void refresh() override {
    const fs::path path = current_file(finished_);
    std::error_code ec;
    const auto time = fs::last_write_time(path, ec);
    if (ec) return;
    const auto size = fs::file_size(path, ec);
    if (reader_ && path == read_path_ && time == seen_ && size == size_) return;
    reader_.reset();
    entries_.clear();
    reader_.emplace(path.string());  // InputError (shown in the page) if HDF5 cannot read it
    read_path_ = path;
    seen_ = time;
    size_ = size;
    species_.clear();
    for (const std::string& name : reader_->species_names())
      species_.push_back(index_of(name, scenario_.species, file(), "species"));
    bodies_.clear();
    for (const std::string& name : reader_->group_names())
      bodies_.push_back(index_of(name, scenario_.bodies, file(), "body"));
    for (std::size_t k = 0; k < reader_->steps().size(); ++k)
      entries_.push_back({reader_->steps()[k], reader_->times()[k]});
  }

  const std::vector<FrameEntry>& frames() const override { return entries_; }

  ViewFrame read(std::size_t k) override {
    if (!reader_) throw std::out_of_range("the H5MD trajectory is not open");
    const std::string name = fmt::format("{} (frame {})", file(), k);
    const H5mdFrame h = reader_->read(k);
    const int dim = reader_->dimension();
    std::vector<std::size_t> kept;  // slots of particles present in this frame
    for (std::size_t s = 0; s < h.id.size(); ++s)
      if (h.id[s] >= 0) kept.push_back(s);
    ViewFrame f;
    f.step = h.step;
    f.time = h.time;
    f.n = kept.size();
    f.position.assign(3 * f.n, 0.0f);
    f.id.resize(f.n);
    f.species.resize(f.n);
    const auto& species = reader_->species();
    const auto& groups = reader_->groups();
    if (!groups.empty()) f.body.resize(f.n);
    for (std::size_t i = 0; i < f.n; ++i) {
      const std::size_t s = kept[i];
      for (int d = 0; d < dim; ++d)
        f.position[3 * i + d] = static_cast<float>(h.position[s * dim + d]);
      f.id[i] = static_cast<std::uint32_t>(h.id[s]);
      f.species[i] = species_[checked_index(species[s], species_.size(), name, "species")];
      if (!groups.empty())
        f.body[i] = bodies_[checked_index(groups[s], bodies_.size(), name, "body")];
    }
    for (const H5mdColumn& c : h.columns) {
      std::vector<double> values(f.n * static_cast<std::size_t>(c.width));
      for (std::size_t i = 0; i < f.n; ++i)
        for (int w = 0; w < c.width; ++w) values[i * c.width + w] = c.values[kept[i] * c.width + w];
      // H5MD holds a 2D run's vectors with 2 components: named x, y as the other formats'.
      add_components(f, c.name, c.width, values, scenario_.simulation.dimension);
    }
    finish_frame(f, name);
    return f;
  }

  std::string format() const override { return "h5md"; }
  std::string file() const override { return fs::relative(current_file(finished_), run_).string(); }

 private:
  fs::path run_, finished_, read_path_;
  const Scenario& scenario_;
  std::optional<H5mdReader> reader_;
  fs::file_time_type seen_{};
  std::uintmax_t size_ = 0;
  std::vector<std::uint16_t> species_, bodies_;  // the file's name indices -> the scenario's
  std::vector<FrameEntry> entries_;
};

}  // namespace

std::unique_ptr<TrajectorySource> open_trajectory(const fs::path& run, const Scenario& scenario,
                                                  std::string& why) {
  // The first text or VTU trajectory (they can be followed while the run writes them), else the
  // first H5MD one (read once the run has closed it).
  std::vector<std::string> others;
  const OutputSpec* h5md = nullptr;
  for (const OutputSpec& spec : scenario.output.trajectories) {
    const fs::path path = run / trajectory_file(spec);
    if (spec.format == "extxyz") return std::make_unique<ExtxyzSource>(run, path, scenario);
    if (spec.format == "lammps-dump") return std::make_unique<DumpSource>(run, path, scenario);
    if (spec.format == "vtu") return std::make_unique<VtuSource>(run, path, scenario);
    if (spec.format == "h5md" && !h5md) h5md = &spec;
    others.push_back(spec.format);
  }
  if (h5md) return std::make_unique<H5mdSource>(run, run / trajectory_file(*h5md), scenario);
  why = others.empty() ? "the run wrote no trajectory"
                       : fmt::format(
                             "the run wrote only {} trajectories; the viewer reads "
                             "extxyz, lammps-dump, vtu and h5md",
                             fmt::join(others, ", "));
  return nullptr;
}

}  // namespace macromd::view
