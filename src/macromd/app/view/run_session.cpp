#include "macromd/app/view/run_session.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "macromd/app/run_directory.hpp"
#include "macromd/app/view/binary_packet.hpp"
#include "macromd/app/wall_position.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/field_csv_reader.hpp"
#include "macromd/scenario/parse.hpp"

namespace macromd::view {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kCachedFrames = 3;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

json scenario_json(const Scenario& s) {
  json j;
  j["name"] = s.simulation.name;
  j["dimension"] = s.simulation.dimension;
  j["timestep"] = s.simulation.timestep;
  j["box"] = {{"lo", s.box.lo}, {"hi", s.box.hi}, {"boundary", s.box.boundary}};
  j["species"] = json::array();
  for (const SpeciesSection& sp : s.species)
    j["species"].push_back(
        {{"name", sp.name}, {"mass", sp.mass}, {"sigma", sp.sigma}, {"epsilon", sp.epsilon}});
  j["bodies"] = json::array();
  for (const BodySection& b : s.bodies)
    j["bodies"].push_back({{"name", b.name},
                           {"species", b.species},
                           {"role", b.role},
                           {"velocity", b.velocity},
                           {"start", b.start},
                           {"stop", b.stop ? json(*b.stop) : json(nullptr)}});
  j["walls"] = json::array();
  for (const WallSection& w : s.walls)
    j["walls"].push_back({{"name", w.name},
                          {"axis", w.axis},
                          {"position", w.position},
                          {"side", w.side},
                          {"kind", w.kind},
                          {"velocity", w.velocity},
                          {"start", w.start},
                          {"stop", w.stop ? json(*w.stop) : json(nullptr)}});
  j["stages"] = json::array();
  std::int64_t step = 0;
  for (const StageSection& st : s.stages) {
    j["stages"].push_back({{"name", st.name},
                           {"step", step},
                           {"time", static_cast<double>(step) * s.simulation.timestep},
                           {"steps", st.steps}});
    step += st.steps;
  }
  return j;
}

fs::path finished_or_part(const fs::path& path) {
  if (fs::exists(path)) return path;
  return path.string() + ".part";
}

}  // namespace

RunSession::RunSession(const fs::path& run_dir) {
  std::error_code ec;
  root_ = fs::canonical(run_dir, ec);
  if (ec || !fs::is_directory(root_) || !fs::exists(root_ / "scenario.resolved.toml"))
    throw InputError(fmt::format("{} is not a run directory (it has no scenario.resolved.toml)",
                                 run_dir.string()),
                     {}, "give a directory written by macromd run, or a scenario file");
  scenario_ = load_scenario((root_ / "scenario.resolved.toml").string());
  trajectory_ = open_trajectory(root_, scenario_, no_trajectory_);
}

bool RunSession::live() const {
  const fs::path lock = root_ / kLockFileName;
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  // A run holds an exclusive lock while it writes; a shared one is refused then.
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
  if (!held) ::flock(fd, LOCK_UN);
  ::close(fd);
  return held;
}

json RunSession::metadata() {
  std::lock_guard lock(mutex_);
  json j;
  j["run"] = root_.filename().string();
  j["scenario"] = scenario_json(scenario_);
  j["manifest"] = nullptr;
  if (const fs::path m = root_ / "manifest.json"; fs::exists(m)) {
    try {
      j["manifest"] = json::parse(slurp(m));
    } catch (const json::exception& e) {
      j["manifest_error"] = fmt::format("manifest.json: {}", e.what());
    }
  }
  j["trajectory"] = trajectory_
                        ? json{{"format", trajectory_->format()}, {"file", trajectory_->file()}}
                        : json{{"error", no_trajectory_}};
  return j;
}

json RunSession::frame_index() {
  std::lock_guard lock(mutex_);
  json j;
  j["live"] = live();
  j["frames"] = json::array();
  if (!trajectory_) {
    j["error"] = no_trajectory_;
    return j;
  }
  try {
    trajectory_->refresh();
  } catch (const std::exception& e) {
    j["error"] = e.what();
  }
  for (const FrameEntry& f : trajectory_->frames()) {
    json walls = json::array();  // where each [[wall]] stands at this frame
    for (const WallSection& w : scenario_.walls)
      walls.push_back(wall_position_after(scenario_, w, f.step));
    j["frames"].push_back({{"step", f.step}, {"time", f.time}, {"walls", std::move(walls)}});
  }
  j["format"] = trajectory_->format();
  j["file"] = trajectory_->file();
  return j;
}

std::shared_ptr<const std::string> RunSession::frame(std::size_t k) {
  std::lock_guard lock(mutex_);
  if (!trajectory_) throw std::out_of_range(no_trajectory_);
  if (k >= trajectory_->frames().size()) trajectory_->refresh();
  if (k >= trajectory_->frames().size())
    throw std::out_of_range(fmt::format("frame {} is not in the trajectory ({} frames)", k,
                                        trajectory_->frames().size()));
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->first == k) {
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front().second;
    }
  cache_.emplace_front(k, std::make_shared<const std::string>(trajectory_->read(k).packet()));
  if (cache_.size() > kCachedFrames) cache_.pop_back();
  return cache_.front().second;
}

json RunSession::thermo() {
  std::lock_guard lock(mutex_);
  const fs::path path = finished_or_part(root_ / "thermo.csv");
  json j;
  j["columns"] = json::array();
  j["values"] = json::array();
  j["stages"] = scenario_json(scenario_)["stages"];
  std::ifstream in(path);
  if (!in) {
    j["error"] = "the run has no thermo.csv yet";
    return j;
  }
  std::string line;
  std::vector<std::vector<double>> values;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (j["columns"].empty()) {
      for (const std::string& c : cells) j["columns"].push_back(c);
      values.resize(cells.size());
      continue;
    }
    // A row still being written (the .part's last, no line break yet) or a malformed one ends
    // the table here; only the second is an error.
    if (cells.size() != values.size() || in.eof()) {
      if (cells.size() != values.size() && (!in.eof() || path.extension() != ".part"))
        j["error"] = fmt::format("{}:{}: {} values, the header has {}", path.filename().string(),
                                 line_no, cells.size(), values.size());
      break;
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      values[c].push_back(end == cells[c].c_str() ? std::nan("") : v);
    }
  }
  for (const auto& column : values) {
    json col = json::array();
    for (const double v : column) col.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    j["values"].push_back(std::move(col));
  }
  return j;
}

json RunSession::fields() {
  std::lock_guard lock(mutex_);
  json j;
  j["outputs"] = json::object();
  // The field outputs are the folders under fields/ (list_field_windows checks a name the same
  // way), so a window written since the last call is listed.
  std::error_code ec;
  std::vector<std::string> names;
  if (fs::is_directory(root_ / "fields", ec))
    for (const auto& e : fs::directory_iterator(root_ / "fields", ec))
      if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    json windows = json::array();
    for (const FieldWindowFile& w : list_field_windows(root_.string(), name))
      windows.push_back({{"step", w.step},
                         {"time", static_cast<double>(w.step) * scenario_.simulation.timestep}});
    j["outputs"][name] = std::move(windows);
  }
  return j;
}

std::string RunSession::field_window(const std::string& name, std::int64_t step) {
  std::lock_guard lock(mutex_);
  std::vector<FieldWindowFile> windows;
  try {
    windows = list_field_windows(root_.string(), name);
  } catch (const InputError& e) {
    throw std::out_of_range(e.what());
  }
  for (const FieldWindowFile& w : windows) {
    if (w.step != step) continue;
    const FieldData data = read_field_csv(w.path);
    BinaryPacket p({{"name", name},
                    {"dimension", data.dimension},
                    {"step", data.step},
                    {"time", data.time},
                    {"samples", data.samples},
                    {"lo", data.lo},
                    {"hi", data.hi},
                    {"cells", data.cells},
                    {"cell_size", data.cell_size},
                    {"fields", data.field_names()}});
    for (std::size_t c = 0; c < data.columns.size(); ++c) {
      std::vector<float> v(data.values[c].begin(), data.values[c].end());
      p.add(data.columns[c], std::span<const float>(v));
    }
    return p.finish();
  }
  throw std::out_of_range(fmt::format("field output '{}' has no window at step {}", name, step));
}

}  // namespace macromd::view
