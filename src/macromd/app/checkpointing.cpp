#include "macromd/app/checkpointing.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "macromd/scenario/parse.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

std::string folder_of(const std::string& run_dir) {
  return (fs::path(run_dir) / kCheckpointFolder).string();
}

const std::string& section(const Checkpoint& c, const std::string& path, const char* name) {
  const std::string* bytes = c.find(name);
  if (!bytes) throw CheckpointError(fmt::format("checkpoint {} has no '{}' section", path, name));
  return *bytes;
}

}  // namespace

std::uint64_t scenario_hash(const Scenario& scenario) {
  return checksum64(to_resolved_toml(scenario));
}

template <int D>
Checkpointing<D>::Checkpointing(const CheckpointSettings& settings, const std::string& run_dir,
                                std::uint64_t scenario_hash)
    : settings_(settings),
      run_dir_(run_dir),
      scenario_hash_(scenario_hash),
      store_(folder_of(run_dir), static_cast<int>(settings.keep)),
      last_(std::chrono::steady_clock::now()) {}

template <int D>
bool Checkpointing<D>::due(std::int64_t step) const {
  if (settings_.every > 0 && step % settings_.every == 0) return true;
  if (settings_.minutes <= 0) return false;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
  return elapsed >= 60.0 * settings_.minutes;
}

template <int D>
std::string Checkpointing<D>::write(const Simulation<D>& sim, const RunPosition& position) {
  Checkpoint c;
  c.dimension = D;
  c.scenario_hash = scenario_hash_;
  c.step = sim.system().step;
  StateWriter where;
  where.tag("position");
  where.put<std::uint64_t>(position.stage);
  where.put(position.stage_done);
  where.put(position.first_step);
  StateWriter engine;
  sim.write_state(engine);
  StateWriter outputs;
  write_output_records(outputs, record_output_files(run_dir_));
  c.sections = {
      {"position", where.bytes()}, {"engine", engine.bytes()}, {"outputs", outputs.bytes()}};
  const std::string path = store_.write(c);
  last_ = std::chrono::steady_clock::now();
  return path;
}

LoadedCheckpoint load_checkpoint(const std::string& run_dir, int dimension,
                                 std::uint64_t scenario_hash) {
  const CheckpointStore store(folder_of(run_dir), 1);
  CheckpointExpectation expected;
  expected.dimension = dimension;
  expected.scenario_hash = scenario_hash;
  CheckpointStore::Found found = store.newest_valid(expected);
  LoadedCheckpoint loaded;
  loaded.path = found.path;
  loaded.rejected = std::move(found.rejected);
  loaded.checkpoint = std::move(found.checkpoint);
  try {
    StateReader where(section(loaded.checkpoint, loaded.path, "position"));
    where.expect("position");
    loaded.position.stage = where.get<std::uint64_t>();
    loaded.position.stage_done = where.get<std::int64_t>();
    loaded.position.first_step = where.get<std::int64_t>();
    StateReader outputs(section(loaded.checkpoint, loaded.path, "outputs"));
    loaded.outputs = read_output_records(outputs);
  } catch (const RunError& e) {
    throw CheckpointError(fmt::format("checkpoint {}: {}", loaded.path, e.what()));
  }
  return loaded;
}

template class Checkpointing<2>;
template class Checkpointing<3>;

}  // namespace macromd
