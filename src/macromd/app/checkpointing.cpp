#include "macromd/app/checkpointing.hpp"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>

#include "macromd/parallel/agreed_failure.hpp"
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
  if (!comm_) return due_here(step);
  if (settings_.every > 0 && step % settings_.every == 0) return true;  // the same on every rank
  // Wall time differs between ranks: rank 0's decides, looked at every kTimeCheckSteps steps
  // only, so that a run does not pay for a message every step.
  constexpr std::int64_t kTimeCheckSteps = 64;
  if (settings_.minutes <= 0 || step % kTimeCheckSteps != 0) return false;
  std::int64_t due = comm_->root() && due_here(step) ? 1 : 0;
  comm_->max_in_place({&due, 1});
  return due != 0;
}

template <int D>
bool Checkpointing<D>::due_here(std::int64_t step) const {
  if (settings_.every > 0 && step % settings_.every == 0) return true;
  if (settings_.minutes <= 0) return false;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
  return elapsed >= 60.0 * settings_.minutes;
}

template <int D>
std::string Checkpointing<D>::write(const Simulation<D>& sim, const RunPosition& position) {
  StateWriter engine;
  sim.write_state(engine);  // collective on several ranks; rank 0's holds the state
  if (!comm_) return write_file(engine.bytes(), sim.system().step, position);
  StateWriter layout;  // for a bitwise resume on as many ranks
  sim.write_layout(layout);
  std::string path;
  run_agreed(*comm_, [&] {
    if (comm_->root()) path = write_file(engine.bytes(), sim.system().step, position, &layout);
  });
  last_ = std::chrono::steady_clock::now();
  return path;
}

template <int D>
std::string Checkpointing<D>::write_file(const std::string& engine, std::int64_t step,
                                         const RunPosition& position, const StateWriter* layout) {
  Checkpoint c;
  c.dimension = D;
  c.scenario_hash = scenario_hash_;
  c.step = step;
  StateWriter where;
  where.tag("position");
  where.put<std::uint64_t>(position.stage);
  where.put(position.stage_done);
  where.put(position.first_step);
  StateWriter outputs;
  write_output_records(outputs, record_output_files(run_dir_));
  c.sections = {{"position", where.bytes()}, {"engine", engine}, {"outputs", outputs.bytes()}};
  if (layout) c.sections.push_back({"layout", layout->bytes()});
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

LoadedCheckpoint load_checkpoint_on_ranks(const Communicator& comm, const std::string& run_dir,
                                          int dimension, std::uint64_t scenario_hash) {
  if (comm.size() == 1) return load_checkpoint(run_dir, dimension, scenario_hash);
  LoadedCheckpoint loaded;
  std::exception_ptr failure;
  std::int64_t status = 0;  // 0: read; else the exit status of the refusal (2 bad input, 1 other)
  if (comm.root()) {
    try {
      loaded = load_checkpoint(run_dir, dimension, scenario_hash);
    } catch (const InputError&) {
      failure = std::current_exception();
      status = 2;
    } catch (...) {
      failure = std::current_exception();
      status = 1;
    }
  }
  comm.max_in_place({&status, 1});
  if (failure) std::rethrow_exception(failure);
  if (status == 2) throw CheckpointError("refused on rank 0");  // rank 0 says why (main)
  if (status != 0) throw RunError("failed on rank 0");
  StateWriter sent;  // where the run stands, and the engine state
  if (comm.root()) {
    sent.put(loaded.checkpoint.step);
    sent.put<std::uint64_t>(loaded.position.stage);
    sent.put(loaded.position.stage_done);
    sent.put(loaded.position.first_step);
    sent.put_string(*loaded.checkpoint.find("engine"));
    const std::string* layout = loaded.checkpoint.find("layout");
    sent.put_string(layout ? *layout : std::string());
  }
  std::vector<std::byte> bytes;
  if (comm.root()) {
    const std::string& b = sent.bytes();
    bytes.resize(b.size());
    std::memcpy(bytes.data(), b.data(), b.size());
  }
  comm.broadcast(bytes, 0);
  if (comm.root()) return loaded;
  StateReader got(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  loaded.checkpoint.dimension = dimension;
  loaded.checkpoint.scenario_hash = scenario_hash;
  loaded.checkpoint.step = got.get<std::int64_t>();
  loaded.position.stage = got.get<std::uint64_t>();
  loaded.position.stage_done = got.get<std::int64_t>();
  loaded.position.first_step = got.get<std::int64_t>();
  loaded.checkpoint.sections = {{"engine", got.get_string()}};
  if (std::string layout = got.get_string(); !layout.empty())
    loaded.checkpoint.sections.push_back({"layout", std::move(layout)});
  return loaded;
}

template class Checkpointing<2>;
template class Checkpointing<3>;

}  // namespace macromd
