#pragma once
// The scenario editor of `macromd view SCENARIO` (the paper's XEDS): the text of the one scenario
// file it opened, checked as the user types by the same path as `macromd check` (parse_scenario,
// then validate_outputs; build_model for the preview), saved only next to the original, and run
// by starting `macromd run` as a child process.
#include <sys/types.h>

#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

namespace macromd::view {

class ScenarioEditor {
 public:
  // `file` must be a readable scenario; InputError otherwise.
  explicit ScenarioEditor(const std::filesystem::path& file);

  [[nodiscard]] nlohmann::json opened() const;  // {"file", "name", "folder", "text"}
  // {"ok": bool, "errors": [{"file", "line", "column", "message", "hint"}]}: the first error the
  // validator reports (it stops at the first), positions 1-based, 0 when unknown.
  [[nodiscard]] nlohmann::json validate(const std::string& text) const;
  // The built initial configuration as a BinaryPacket (header: ok, bodies [{name, role,
  // particles}], box, dimension; arrays position, species, body), or the validation error as
  // JSON text with ok false (`is_json` set).
  [[nodiscard]] std::string preview(const std::string& text, bool& is_json) const;
  // Writes `text` to `name` in the scenario's folder: the file it opened, or a new file there
  // (a plain name ending in .toml that does not exist yet). InputError for anything else.
  // Returns the path written.
  std::filesystem::path save(const std::string& name, const std::string& text);
  // Starts `macromd run FILE --out RUN` on the last saved (or opened) file, where RUN is
  // runs/<simulation.name> in the scenario's folder, or runs/<name>-2, -3, ... when that exists
  // and this editor did not make it (a run directory it made is run into again, with --force);
  // returns RUN. InputError if a run is going or the file does not validate.
  std::filesystem::path start_run(const std::filesystem::path& binary);
  // {"running": bool, "exit": code or null, "run_dir"}.
  [[nodiscard]] nlohmann::json run_status();

 private:
  std::filesystem::path file_, folder_, last_saved_;
  std::string original_text_;
  mutable std::mutex mutex_;
  pid_t child_ = -1;
  std::optional<int> exit_code_;
  std::filesystem::path run_dir_;
  std::set<std::filesystem::path> made_runs_;  // run directories this editor's runs created
};

}  // namespace macromd::view
