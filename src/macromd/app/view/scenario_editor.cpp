#include "macromd/app/view/scenario_editor.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

#include "macromd/app/outputs.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/app/view/binary_packet.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/setup/build_model.hpp"

extern char** environ;

namespace macromd::view {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json error_json(const InputError& e) {
  return {{"file", e.where().file}, {"line", e.where().line}, {"column", e.where().column},
          {"message", e.what()},    {"hint", e.hint()},       {"formatted", e.formatted()}};
}

template <int D>
std::string preview_packet(const Scenario& scenario) {
  const Model<D> model = build_model<D>(scenario);
  const auto& p = model.system.particles;
  const std::size_t n = p.n_local();
  json bodies = json::array();
  for (const BodyReport& b : model.bodies)
    bodies.push_back({{"name", b.name}, {"role", b.role}, {"particles", b.particles}});
  BinaryPacket packet({{"ok", true},
                       {"n", n},
                       {"dimension", D},
                       {"bodies", bodies},
                       {"box", {{"lo", scenario.box.lo}, {"hi", scenario.box.hi}}}});
  std::vector<float> position(3 * n, 0.0f);
  std::vector<std::uint16_t> species(n), body(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) position[3 * i + d] = static_cast<float>(p.x[d][i]);
    species[i] = static_cast<std::uint16_t>(p.species[i]);
    body[i] = static_cast<std::uint16_t>(p.group[i]);
  }
  packet.add("position", std::span<const float>(position));
  packet.add("species", std::span<const std::uint16_t>(species));
  packet.add("body", std::span<const std::uint16_t>(body));
  return packet.finish();
}

bool plain_toml_name(const std::string& name) {
  if (name.size() < 6 || name.size() > 200 || name.substr(name.size() - 5) != ".toml") return false;
  if (name.front() == '.') return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return false;
  return true;
}

}  // namespace

ScenarioEditor::ScenarioEditor(const fs::path& file) {
  std::error_code ec;
  file_ = fs::canonical(file, ec);
  if (ec || !fs::is_regular_file(file_))
    throw InputError(fmt::format("{}: no such scenario file", file.string()));
  folder_ = file_.parent_path();
  last_saved_ = file_;
  std::ifstream in(file_, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  original_text_ = std::move(text).str();
}

json ScenarioEditor::opened() const {
  std::lock_guard lock(mutex_);
  std::ifstream in(last_saved_, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return {{"file", file_.string()},
          {"name", last_saved_.filename().string()},
          {"folder", folder_.string()},
          {"text", text.str()}};
}

json ScenarioEditor::validate(const std::string& text) const {
  try {
    const Scenario scenario = parse_scenario(text, file_.string(), folder_.string());
    validate_outputs(scenario);
    return {{"ok", true}, {"errors", json::array()}};
  } catch (const InputError& e) {
    return {{"ok", false}, {"errors", json::array({error_json(e)})}};
  } catch (const std::exception& e) {
    return {{"ok", false},
            {"errors", json::array({{{"file", file_.string()},
                                     {"line", 0},
                                     {"column", 0},
                                     {"message", e.what()},
                                     {"formatted", e.what()}}})}};
  }
}

std::string ScenarioEditor::preview(const std::string& text, bool& is_json) const {
  is_json = true;
  try {
    const Scenario scenario = parse_scenario(text, file_.string(), folder_.string());
    validate_outputs(scenario);
    std::string packet =
        with_dimension(scenario, [&]<int D>() { return preview_packet<D>(scenario); });
    is_json = false;
    return packet;
  } catch (const InputError& e) {
    return json{{"ok", false}, {"errors", json::array({error_json(e)})}}.dump();
  } catch (const std::exception& e) {
    return json{{"ok", false},
                {"errors", json::array({{{"line", 0}, {"column", 0}, {"message", e.what()}}})}}
        .dump();
  }
}

fs::path ScenarioEditor::save(const std::string& name, const std::string& text) {
  std::lock_guard lock(mutex_);
  fs::path target;
  if (name.empty() || name == file_.filename().string()) {
    target = file_;
  } else if (name == last_saved_.filename().string()) {
    target = last_saved_;
  } else {
    if (!plain_toml_name(name))
      throw InputError(fmt::format("'{}' is not a plain file name ending in .toml", name), {},
                       "letters, digits, '-', '_' and '.'; the file goes next to the original");
    target = folder_ / name;
    if (fs::exists(fs::symlink_status(target)))
      throw InputError(
          fmt::format("{} exists and is not the file the editor opened; "
                      "choose a new name",
                      target.string()));
  }
  write_file_atomically(target.string(), text);
  last_saved_ = target;
  return target;
}

fs::path ScenarioEditor::start_run(const fs::path& binary) {
  std::lock_guard lock(mutex_);
  if (child_ > 0 && !exit_code_) throw InputError("a run is going already");
  const Scenario scenario = load_scenario(last_saved_.string());
  validate_outputs(scenario);
  // The run directory goes in the scenario's folder, under runs/: one this editor made before is
  // run into again (--force), one it did not make is never touched (the next free name is taken).
  const fs::path runs = folder_ / "runs";
  const std::string& name = scenario.simulation.name;
  fs::path dir = runs / name;
  std::error_code ec;
  for (int k = 2; !made_runs_.contains(dir) && fs::exists(fs::symlink_status(dir, ec)); ++k) {
    if (k > 999) throw InputError(fmt::format("{}: no free run directory name", runs.string()));
    dir = runs / fmt::format("{}-{}", name, k);
  }
  run_dir_ = dir;
  std::vector<std::string> args = {binary.string(),   "run",    last_saved_.string(), "--out",
                                   run_dir_.string(), "--quiet"};
  if (made_runs_.contains(run_dir_)) args.push_back("--force");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw RunError(fmt::format("cannot start {}", binary.string()));
  child_ = pid;
  exit_code_.reset();
  made_runs_.insert(run_dir_);
  return run_dir_;
}

json ScenarioEditor::run_status() {
  std::lock_guard lock(mutex_);
  if (child_ > 0 && !exit_code_) {
    int status = 0;
    if (waitpid(child_, &status, WNOHANG) == child_)
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  return {{"running", child_ > 0 && !exit_code_},
          {"exit", exit_code_ ? json(*exit_code_) : json(nullptr)},
          {"run_dir", run_dir_.string()}};
}

}  // namespace macromd::view
