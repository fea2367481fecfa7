#pragma once
// What `macromd view` knows of one run directory, read on request and followed while the run
// writes (docs/viewer.md): its metadata (manifest, resolved scenario), the trajectory's frames,
// thermo.csv (or .part) and the field windows. Every answer is JSON or a BinaryPacket; every
// failure to read a file is an InputError for the page, never a crash. Thread-safe (one lock).
#include <filesystem>
#include <list>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "macromd/app/view/trajectory_source.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd::view {

class RunSession {
 public:
  // InputError when `run_dir` is not a run directory (no scenario.resolved.toml).
  explicit RunSession(const std::filesystem::path& run_dir);

  [[nodiscard]] const std::filesystem::path& root() const noexcept { return root_; }
  [[nodiscard]] nlohmann::json metadata();
  // {"frames": [{"step", "time", "walls"}], "format", "file", "live", "error"?}; looks for new
  // frames. "walls": where each [[wall]] stands at that step (app/wall_position).
  [[nodiscard]] nlohmann::json frame_index();
  // Frame k as a BinaryPacket; std::out_of_range when k is not listed.
  [[nodiscard]] std::shared_ptr<const std::string> frame(std::size_t k);
  // {"columns": [names], "values": [[column values]], "stages": [{"name", "step", "time"}]}.
  [[nodiscard]] nlohmann::json thermo();
  // {"outputs": {name: [{"step", "time"}]}} of the grid field outputs.
  [[nodiscard]] nlohmann::json fields();
  // One window: header {dimension, step, time, lo, hi, cells, cell_size}, arrays per column.
  [[nodiscard]] std::string field_window(const std::string& name, std::int64_t step);
  // Whether a run still writes the directory (it holds macromd.lock).
  [[nodiscard]] bool live() const;

 private:
  std::mutex mutex_;
  std::filesystem::path root_;
  Scenario scenario_;
  std::unique_ptr<TrajectorySource> trajectory_;
  std::string no_trajectory_;
  // Recent frame packets, newest first; shared with the answers that are sending them, so that a
  // 30 MB packet of a million particles is not copied on its way out.
  std::list<std::pair<std::size_t, std::shared_ptr<const std::string>>> cache_;
};

}  // namespace macromd::view
