// `macromd run`: validate everything, then create the run directory, write the resolved
// scenario and manifest, run the stages with thermo log, progress and checkpoints, and complete
// the files. `macromd resume` is the same run, continued from a checkpoint of its directory.
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "macromd/app/checkpointing.hpp"
#include "macromd/app/commands.hpp"
#include "macromd/app/distributed_run.hpp"
#include "macromd/app/field_outputs.hpp"
#include "macromd/app/manifest.hpp"
#include "macromd/app/memory_estimate.hpp"
#include "macromd/app/outputs.hpp"
#include "macromd/app/progress.hpp"
#include "macromd/app/run_directory.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/app/stop_signals.hpp"
#include "macromd/app/system_frame.hpp"
#include "macromd/core/error.hpp"
#include "macromd/core/instability_error.hpp"
#include "macromd/core/stop_request.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/io/extxyz.hpp"
#include "macromd/io/output_start.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/io/timing_log.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/parallel/agreed_failure.hpp"
#include "macromd/render/snapshot_observer.hpp"
#include "macromd/setup/build_model.hpp"
#include "macromd/setup/scenario_units.hpp"
#include "macromd/setup/step_operations.hpp"

namespace macromd {
namespace {

// Exit statuses of a run (README.md, docs/reliability.md): 0 completed, 1 failed, 3 unstable, 128 +
// signal interrupted (130 SIGINT, 143 SIGTERM); 2, bad input, comes from main's InputError handler.
constexpr int kFailed = 1;
constexpr int kUnstable = 3;

// Writes the last good state of an unstable run beside its manifest; returns what to add to the
// message (where it is, or why it is not there).
template <int D>
std::string write_last_good(const Simulation<D>& sim, const LastGoodState<D>& good,
                            const std::string& path) {
  if (good.empty()) return "; no finite state was kept";
  try {
    write_extxyz(path, last_good_frame(sim.system(), good));
  } catch (const std::exception& e) {
    return fmt::format("; the last good state could not be written: {}", e.what());
  }
  return fmt::format("; the last finite state (step {}) is in {}", good.step, path);
}

// Seconds per phase of the step and their share of the timed total (also in manifest.json).
std::string phase_table(const PhaseTimers& timers) {
  const double total = timers.total();
  std::string table = fmt::format("  {:<12} {:>10} {:>7}\n", "phase", "seconds", "share");
  for (int k = 0; k < kPhaseCount; ++k) {
    const double s = timers.seconds(static_cast<Phase>(k));
    table += fmt::format("  {:<12} {:>10.3f} {:>6.1f}%\n", kPhaseName[k], s,
                         total > 0 ? 100.0 * s / total : 0.0);
  }
  return table;
}

// Where a resumed run continues from (nullptr: a run from its start).
struct ResumeFrom {
  std::string dir;
  LoadedCheckpoint checkpoint;
};

// Whether every rank stops here (a signal on any; mpirun forwards them to all).
int agreed_stop(const Communicator& comm) {
  std::int64_t signal_number = stop_requested();
  comm.max_in_place({&signal_number, 1});
  return static_cast<int>(signal_number);
}

// The signal that stops the run, 0 if none: on several ranks, agreed by all (collective, so
// every rank asks as often, at the same points).
int stop_signal(const Communicator* ranks) {
  return ranks ? agreed_stop(*ranks) : stop_requested();
}

// Runs the stages from `from` on, with a checkpoint whenever one is due and when a signal
// stops the run; `from` follows the run. On several ranks (`ranks`) every rank runs it alike,
// every decision agreed: stops, due checkpoints (Checkpointing), failures (AgreedFailure).
template <int D>
void run_stages(Simulation<D>& sim, const Scenario& scenario, Checkpointing<D>& checkpoints,
                RunPosition& from, const Communicator* ranks) {
  const auto due = [&] { return checkpoints.due(sim.system().step); };
  const auto stop = [&] { return stop_signal(ranks) != 0; };
  for (std::size_t k = from.stage; k < scenario.stages.size() && !stop(); ++k) {
    if (k != from.stage || from.stage_done == 0) sim.begin_stage(k);  // its settings take effect
    from.stage = k;
    while (from.stage_done < scenario.stages[k].steps && !stop()) {
      const std::int64_t before = sim.system().step;
      sim.run(scenario.stages[k].steps - from.stage_done, due);
      from.stage_done += sim.system().step - before;
      if (!stop() && due()) checkpoints.write(sim, from);
    }
    if (stop()) break;
    if (k + 1 < scenario.stages.size()) from.stage_done = 0;
  }
  if (stop()) checkpoints.write(sim, from);
}

// A rank that fails during a run over several ranks, while the others may wait for it in a
// collective: it says why and ends them all (MPI_Abort) with the status a serial run would have.
template <int D>
[[noreturn]] void end_every_rank(const Communicator& comm, const Simulation<D>& sim,
                                 const std::exception& e) {
  const bool unstable = dynamic_cast<const InstabilityError*>(&e) != nullptr;
  std::cerr << fmt::format("error on rank {} of {} at step {}: {}\n", comm.rank(), comm.size(),
                           sim.system().step, e.what());
  std::cerr.flush();
  comm.abort(unstable ? kUnstable : kFailed);
}

// Rank 0 of a run over several ranks tells the others whether it could create the run
// directory and outputs (status 0), or with which status it fails (it says why; main).
struct OutputsAgreement {
  const Communicator* comm = nullptr;  // set while the others wait
  void tell(int status) {
    if (!comm) return;
    std::int64_t s = status;
    comm->max_in_place({&s, 1});
    comm = nullptr;
  }
};

// Continues `sim` from a checkpoint's engine section. On several ranks (collective) a state
// that does not fit is refused on every rank (rank 0 says why, main).
template <int D>
void restore_from(Simulation<D>& sim, const LoadedCheckpoint& checkpoint,
                  const Communicator* ranks) {
  std::string problem;
  try {
    if (const std::string* layout = checkpoint.checkpoint.find("layout"))
      sim.set_resume_layout(*layout);
    StateReader state(*checkpoint.checkpoint.find("engine"));
    sim.restore(state);
  } catch (const RunError& e) {
    problem = e.what();
  }
  const bool refused = ranks ? ranks->any(!problem.empty()) : !problem.empty();
  if (refused) throw CheckpointError(fmt::format("checkpoint {}: {}", checkpoint.path, problem));
}

// A rank other than 0 of a run over several ranks: the same collective steps as rank 0's run,
// without outputs. A failure every rank agreed on ends it with rank 0 (which says why): the
// last good state goes to rank 0.
template <int D>
int follow_run(Simulation<D>& sim, const Scenario& scenario, const Communicator& comm,
               const ResumeFrom* resume) {
  std::int64_t outputs = 0;
  comm.max_in_place({&outputs, 1});
  if (outputs != 0) return static_cast<int>(outputs);
  Checkpointing<D> checkpoints(scenario.output.checkpoint, "", 0);  // rank 0 writes them
  checkpoints.set_ranks(comm);
  RunPosition position;
  position.first_step = sim.system().step;
  if (resume) {
    sim.begin_stage(resume->checkpoint.position.stage);
    restore_from(sim, resume->checkpoint, &comm);
    position = resume->checkpoint.position;
  }
  try {
    sim.setup();
    run_stages(sim, scenario, checkpoints, position, &comm);
    if (const int signal_number = agreed_stop(comm)) return 128 + signal_number;
    sim.finish();
  } catch (const AgreedFailure& e) {
    if (e.unstable) (void)sim.gathered_last_good();
    return e.unstable ? kUnstable : kFailed;
  } catch (const std::exception& e) {
    end_every_rank(comm, sim, e);
  }
  return 0;
}

template <int D>
int run_scenario(const Scenario& scenario, const RunOptions& options, const ResumeFrom* resume,
                 OutputsAgreement& agreement) {
  const StopSignals stop_signals;  // SIGINT, SIGTERM: stop at a step boundary
  validate_outputs(scenario);
  require_memory(estimate_memory<D>(scenario), memory_limit(options.max_memory));
  Model<D> model = build_model<D>(scenario);
  const std::size_t particles = model.system.particles.n_local();
  auto term_energies = std::make_shared<TermEnergies>();  // the thermo's per-term columns
  model.forces.record_term_energies(term_energies);
  Simulation<D> sim = make_simulation(std::move(model), scenario);
  // On several ranks (mpirun, srun) every rank has built the whole model alike, so what one
  // refuses every rank refuses (rank 0 alone says so, main); rank 0 alone writes the outputs.
  const Communicator& comm = Communicator::world();
  std::optional<ProcessorGrid<D>> grid;
  if (comm.size() > 1) {
    grid = distribute_simulation(sim, comm, options.processors);
    sim.set_balance_every(options.balance_every);
  }
  // The last input checks: nothing is written before they pass.
  prepare_from_scenario(sim, scenario);
  if (grid && !comm.root()) return follow_run(sim, scenario, comm, resume);
  if (grid) agreement.comm = &comm;
  const std::optional<UnitsReport> units = scenario_units(scenario);
  const double tau_si = units ? units->units.time() : 0.0;

  const std::string dir =
      resume ? resume->dir
             : (options.out.empty()
                    ? (std::filesystem::path("runs") / scenario.simulation.name).string()
                    : options.out);
  std::vector<std::string> inputs = {scenario.file};
  for (const BodySection& body : scenario.bodies)
    if (body.import) inputs.push_back(body.import->resolved_file);
  if (const int signal_number = grid ? 0 : stop_requested()) {
    std::cerr << "interrupted by " << signal_name(signal_number)
              << " before the run started; nothing was written\n";
    return 128 + signal_number;
  }
  const RunDirectory held =
      resume ? RunDirectory::reopen(dir)
             : RunDirectory::create(dir, options.force, RunDirectoryKind::kRun, inputs);
  const auto in_dir = [&dir](const char* file) {
    return (std::filesystem::path(dir) / file).string();
  };
  RunPosition position;
  position.first_step = sim.system().step;
  if (resume) {
    // The growing files back to the checkpoint, checked; the writers continue them.
    restore_output_files(dir, resume->checkpoint.outputs);
    set_output_start(OutputStart::kContinue);
    position = resume->checkpoint.position;
  } else {
    write_file_atomically(in_dir("scenario.resolved.toml"), to_resolved_toml(scenario));
  }

  Manifest manifest;
  manifest.scenario_file = scenario.file;
  manifest.command_line = options.command_line;
  manifest.name = scenario.simulation.name;
  manifest.dimension = D;
  manifest.seed = scenario.simulation.seed;
  manifest.threads = omp_get_max_threads();
  const char* wait_policy = std::getenv("OMP_WAIT_POLICY");
  manifest.omp_wait_policy = wait_policy ? wait_policy : "libgomp's default (spin, then sleep)";
  manifest.host = host_name();
  manifest.start_time = utc_now_iso8601();
  manifest.particles = static_cast<std::int64_t>(particles);
  manifest.planned_steps = scenario.total_steps();
  if (units) manifest.units = units->units;
  manifest.thermo_norm = scenario.output.thermo_norm;
  manifest.thermo_com = scenario.output.thermo_com;
  if (resume) {
    manifest.resumed_at_step = resume->checkpoint.checkpoint.step;
    manifest.resumed_from = resume->checkpoint.path;
  }
  if (grid) {
    manifest.ranks = comm.size();
    manifest.processors = format_dims<D>(grid->dims);
  }
  write_manifest(in_dir("manifest.json"), manifest);

  const std::int64_t last_step = position.first_step + scenario.total_steps();
  const std::int64_t resume_step =
      resume ? resume->checkpoint.checkpoint.step : position.first_step;
  const bool terminal = isatty(fileno(stderr)) != 0;
  Progress<D>* progress = nullptr;
  if (!options.quiet) {
    auto p = std::make_unique<Progress<D>>(stderr, terminal, resume_step, last_step - resume_step);
    progress = p.get();
    sim.add_observer(std::move(p));
  }
  auto thermo = std::make_unique<ThermoLog<D>>(scenario.output.thermo, in_dir("thermo.csv"),
                                               options.quiet ? nullptr : &std::cout);
  thermo->set_final_step(last_step);
  thermo->set_time_unit_si(tau_si);
  ThermoOptions thermo_options;
  thermo_options.term_energies = term_energies;
  thermo_options.extensive = scenario.output.thermo_norm == "extensive";
  thermo_options.com_removed = scenario.output.thermo_com == "removed";
  for (const std::string& name : scenario.output.thermo_bodies) {
    // Groups are the bodies, in order (build_model).
    for (std::size_t b = 0; b < scenario.bodies.size(); ++b)
      if (scenario.bodies[b].name == name) thermo_options.bodies.push_back(static_cast<int>(b));
    thermo_options.names.push_back(name);
  }
  thermo->set_options(std::move(thermo_options));
  for (const OutputSpec& spec : scenario.output.trajectories) {
    auto writer = make_trajectory_writer<D>(spec, dir);
    writer->set_final_step(last_step);
    sim.add_observer(std::move(writer));
  }
  for (const OutputSpec& spec : scenario.output.images) {
    auto writer = make_image_writer<D>(spec, dir, scenario.simulation.name, tau_si);
    writer->set_final_step(last_step);
    sim.add_observer(std::move(writer));
  }
  // Field, profile and probe outputs sample on their own grid of steps: no final-step extra.
  for (auto& observer : make_field_outputs<D>(scenario, dir)) sim.add_observer(std::move(observer));
  if (terminal && isatty(fileno(stdout))) thermo->set_table_line_prefix("\r\033[K");
  sim.add_observer(std::move(thermo));
  // On several ranks, how evenly they share the work (never in thermo.csv, which stays
  // deterministic).
  TimingLog<D>* timing = nullptr;
  if (grid) {
    auto log = std::make_unique<TimingLog<D>>(scenario.output.thermo, in_dir("timing.csv"), sim);
    log->set_final_step(last_step);
    timing = log.get();
    sim.add_observer(std::move(log));
  }

  Checkpointing<D> checkpoints(scenario.output.checkpoint, dir, scenario_hash(scenario));
  const Communicator* ranks = grid ? &comm : nullptr;
  if (ranks) checkpoints.set_ranks(comm);
  if (resume) {
    for (const std::string& reason : resume->checkpoint.rejected)
      std::cerr << "warning: " << reason << "; using an older checkpoint\n";
    sim.begin_stage(position.stage);  // the settings of the stage the checkpoint is in
    if (ranks) agreement.tell(0);     // the others restore with rank 0 (collective)
    restore_from(sim, resume->checkpoint, ranks);
  }
  if (!options.quiet) {
    if (resume)
      fmt::print("{}: {}D, resuming at step {} of {} from {}, {} thread(s) -> {}\n",
                 scenario.simulation.name, D, resume_step, last_step, resume->checkpoint.path,
                 manifest.threads, dir);
    else
      fmt::print(
          "{}: {}D, {} particles, {} steps in {} stage(s), {} thread(s){} -> {}\n",
          scenario.simulation.name, D, particles, scenario.total_steps(), scenario.stages.size(),
          manifest.threads,
          grid ? fmt::format(", {} ranks ({})", comm.size(), format_dims<D>(grid->dims)) : "", dir);
  }
  std::fflush(stdout);
  agreement.tell(0);  // the outputs exist: the other ranks start

  const auto start = std::chrono::steady_clock::now();
  const std::int64_t first_step = position.first_step;
  int status = 0;
  try {
    sim.setup();  // a resumed run is set up already
    run_stages(sim, scenario, checkpoints, position, ranks);
    if (const int signal_number = stop_signal(ranks)) {
      // Outputs stay as they are (every line and frame so far is flushed; growing files keep
      // their .part names), so the directory shows truthfully how far the run came, and the
      // checkpoint just written lets `macromd resume` go on from here.
      manifest.status = "interrupted";
      manifest.error = fmt::format("stopped by {} at step {} of {}", signal_name(signal_number),
                                   sim.system().step, last_step);
      status = 128 + signal_number;
    } else {
      sim.finish();
      manifest.status = "completed";
    }
  } catch (const AgreedFailure& e) {
    // Every rank knows of it and waits for rank 0 here: the manifest and last good state as a
    // serial run writes them.
    manifest.status = e.unstable ? "unstable" : "failed";
    manifest.error = e.what();
    if (e.unstable)
      manifest.error += write_last_good(sim, sim.gathered_last_good(), in_dir("last_good.extxyz"));
    status = e.unstable ? kUnstable : kFailed;
  } catch (const InstabilityError& e) {
    if (grid) end_every_rank(comm, sim, e);
    manifest.status = "unstable";
    manifest.error = e.what() + write_last_good(sim, sim.last_good(), in_dir("last_good.extxyz"));
    status = kUnstable;
  } catch (const std::exception& e) {
    if (grid) end_every_rank(comm, sim, e);
    manifest.status = "failed";
    manifest.error = e.what();
    status = kFailed;
  }
  if (status != 0 && progress) progress->clear_line();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  manifest.end_time = utc_now_iso8601();
  manifest.steps = sim.system().step - first_step;  // of the whole run, resumed or not
  manifest.wall_seconds = seconds;
  const std::int64_t steps_now = sim.system().step - resume_step;
  manifest.atom_steps_per_second =
      seconds > 0 ? static_cast<double>(particles) * steps_now / seconds : 0.0;
  manifest.neighbor_rebuilds = sim.neighbors().rebuilds();
  manifest.lost = sim.system().lost;
  manifest.exit_status = status;
  for (int k = 0; k < kPhaseCount; ++k)
    manifest.timings.emplace_back(kPhaseName[k], sim.timings().seconds(static_cast<Phase>(k)));
  if (timing) {
    manifest.imbalance = timing->overall_imbalance();
    manifest.balance_every = options.balance_every;
    manifest.balances = sim.balances();
  }
  std::string manifest_problem;  // told after the run's own end, which matters more
  try {
    write_manifest(in_dir("manifest.json"), manifest);
  } catch (const RunError& e) {
    manifest_problem = fmt::format("error: {}\n", e.what());
  }
  if (manifest.status == "interrupted")
    std::cerr << "interrupted: " << manifest.error << "; " << dir
              << " holds every line and frame written so far (files named .part are "
                 "incomplete); continue with: macromd resume "
              << dir << "\n";
  else if (status != 0)
    std::cerr << "error: " << manifest.error << "\n"
              << "the run stopped at step " << sim.system().step << "; " << dir
              << " holds what was written so far (files still named .part are incomplete)\n";
  std::cerr << manifest_problem;
  if (status != 0) return status;
  if (!manifest_problem.empty()) return kFailed;  // completed, but its manifest cannot say so
  if (!options.quiet)
    fmt::print(
        "done: {} steps in {:.2f} s, {:.3g} atom-steps/s, {} neighbour-list rebuilds, "
        "{} particles lost\n",
        steps_now, seconds, manifest.atom_steps_per_second, manifest.neighbor_rebuilds,
        manifest.lost);
  if (!options.quiet) fmt::print("{}", phase_table(sim.timings()));
  return 0;
}

}  // namespace

int run_loaded_scenario(const Scenario& scenario, const RunOptions& options) {
  OutputsAgreement agreement;
  try {
    return with_dimension(
        scenario, [&]<int D>() { return run_scenario<D>(scenario, options, nullptr, agreement); });
  } catch (const InputError&) {
    agreement.tell(2);  // rank 0 could not make the outputs: the other ranks end too
    throw;
  } catch (const std::exception&) {
    agreement.tell(1);
    throw;
  }
}

int resume_command(const ResumeOptions& options) {
  const std::filesystem::path dir(options.run_dir);
  const std::string resolved = (dir / "scenario.resolved.toml").string();
  const Communicator& comm = Communicator::world();
  const bool seen = std::filesystem::exists(resolved);
  // On several ranks every rank reads the resolved scenario: all must see the run directory.
  if (const int blind = comm.min(seen ? comm.size() : comm.rank()); seen && blind < comm.size())
    throw InputError(
        fmt::format("rank {} of {} cannot see {}: a resume on several ranks needs "
                    "the run directory on a file system every rank sees",
                    blind, comm.size(), resolved));
  if (!seen)
    throw InputError(fmt::format("'{}' is not a run directory of macromd: it has no {}",
                                 options.run_dir, "scenario.resolved.toml"));
  {
    std::ifstream in(dir / "manifest.json");
    const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
    if (!manifest.is_discarded() && manifest.value("status", "") == "completed")
      throw InputError(
          fmt::format("the run in '{}' is complete: there is nothing to resume", options.run_dir),
          {}, "run it again with macromd run --force to replace it");
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  // The run as it was resolved when it started: edits of the scenario file since change nothing.
  const Scenario scenario = load_scenario(resolved, {});
  // On several ranks rank 0 reads the checkpoint and sends it to the others.
  ResumeFrom from{options.run_dir,
                  load_checkpoint_on_ranks(Communicator::world(), options.run_dir,
                                           scenario.simulation.dimension, scenario_hash(scenario))};
  RunOptions run;
  run.quiet = options.quiet;
  run.max_memory = options.max_memory;
  run.command_line = options.command_line;
  run.threads = options.threads;
  run.processors = options.processors;
  OutputsAgreement agreement;
  try {
    return with_dimension(
        scenario, [&]<int D>() { return run_scenario<D>(scenario, run, &from, agreement); });
  } catch (const InputError&) {
    agreement.tell(2);
    throw;
  } catch (const std::exception&) {
    agreement.tell(1);
    throw;
  }
}

int run_command(const RunOptions& options) {
  return run_loaded_scenario(load_with_overrides(options), options);
}

}  // namespace macromd
