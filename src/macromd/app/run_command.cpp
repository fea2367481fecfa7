// `macromd run`: validate everything, then create the run directory, write the resolved
// scenario and manifest, run the stages with thermo log and progress, and complete the files.
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "macromd/app/commands.hpp"
#include "macromd/app/field_outputs.hpp"
#include "macromd/app/manifest.hpp"
#include "macromd/app/outputs.hpp"
#include "macromd/app/progress.hpp"
#include "macromd/app/run_directory.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/io/trajectory_factory.hpp"
#include "macromd/render/snapshot_observer.hpp"
#include "macromd/setup/build_model.hpp"
#include "macromd/setup/scenario_units.hpp"
#include "macromd/setup/step_operations.hpp"

namespace macromd {
namespace {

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

template <int D>
int run_scenario(const Scenario& scenario, const RunOptions& options) {
  validate_outputs(scenario);
  Model<D> model = build_model<D>(scenario);
  const std::size_t particles = model.system.particles.n_local();
  Simulation<D> sim = make_simulation(std::move(model), scenario);
  // The last input checks: nothing is written before they pass.
  prepare_from_scenario(sim, scenario);
  const std::optional<UnitsReport> units = scenario_units(scenario);
  const double tau_si = units ? units->units.time() : 0.0;

  const std::string dir = options.out.empty()
                              ? (std::filesystem::path("runs") / scenario.simulation.name).string()
                              : options.out;
  std::vector<std::string> inputs = {scenario.file};
  for (const BodySection& body : scenario.bodies)
    if (body.import) inputs.push_back(body.import->resolved_file);
  const RunDirectory held =
      RunDirectory::create(dir, options.force, RunDirectoryKind::kRun, inputs);
  const auto in_dir = [&dir](const char* file) {
    return (std::filesystem::path(dir) / file).string();
  };
  write_file_atomically(in_dir("scenario.resolved.toml"), to_resolved_toml(scenario));

  Manifest manifest;
  manifest.scenario_file = scenario.file;
  manifest.command_line = options.command_line;
  manifest.name = scenario.simulation.name;
  manifest.dimension = D;
  manifest.seed = scenario.simulation.seed;
  manifest.threads = omp_get_max_threads();
  manifest.host = host_name();
  manifest.start_time = utc_now_iso8601();
  manifest.particles = static_cast<std::int64_t>(particles);
  manifest.planned_steps = scenario.total_steps();
  if (units) manifest.units = units->units;
  write_manifest(in_dir("manifest.json"), manifest);

  const std::int64_t last_step = sim.system().step + scenario.total_steps();
  const bool terminal = isatty(fileno(stderr)) != 0;
  Progress<D>* progress = nullptr;
  if (!options.quiet) {
    auto p =
        std::make_unique<Progress<D>>(stderr, terminal, sim.system().step, scenario.total_steps());
    progress = p.get();
    sim.add_observer(std::move(p));
  }
  auto thermo = std::make_unique<ThermoLog<D>>(scenario.output.thermo, in_dir("thermo.csv"),
                                               options.quiet ? nullptr : &std::cout);
  thermo->set_final_step(last_step);
  thermo->set_time_unit_si(tau_si);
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

  if (!options.quiet)
    fmt::print("{}: {}D, {} particles, {} steps in {} stage(s), {} thread(s) -> {}\n",
               scenario.simulation.name, D, particles, scenario.total_steps(),
               scenario.stages.size(), manifest.threads, dir);
  std::fflush(stdout);

  const auto start = std::chrono::steady_clock::now();
  const std::int64_t first_step = sim.system().step;
  int status = 0;
  try {
    sim.setup();
    for (std::size_t k = 0; k < scenario.stages.size(); ++k) {
      sim.begin_stage(k);  // each step operation takes its settings of the stage
      sim.run(scenario.stages[k].steps);
    }
    sim.finish();
    manifest.status = "completed";
  } catch (const std::exception& e) {
    if (progress) progress->clear_line();
    manifest.status = "failed";
    manifest.error = e.what();
    status = 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  manifest.end_time = utc_now_iso8601();
  manifest.steps = sim.system().step - first_step;
  manifest.wall_seconds = seconds;
  manifest.atom_steps_per_second =
      seconds > 0 ? static_cast<double>(particles) * manifest.steps / seconds : 0.0;
  manifest.neighbor_rebuilds = sim.neighbors().rebuilds();
  manifest.lost = sim.system().lost;
  manifest.exit_status = status;
  for (int k = 0; k < kPhaseCount; ++k)
    manifest.timings.emplace_back(kPhaseName[k], sim.timings().seconds(static_cast<Phase>(k)));
  write_manifest(in_dir("manifest.json"), manifest);
  if (status != 0) {
    std::cerr << "error: " << manifest.error << "\n"
              << "the run stopped at step " << sim.system().step << "; " << dir
              << " holds what was written so far (files still named .part are incomplete)\n";
    return status;
  }
  if (!options.quiet)
    fmt::print(
        "done: {} steps in {:.2f} s, {:.3g} atom-steps/s, {} neighbour-list rebuilds, "
        "{} particles lost\n",
        manifest.steps, seconds, manifest.atom_steps_per_second, manifest.neighbor_rebuilds,
        manifest.lost);
  if (!options.quiet) fmt::print("{}", phase_table(sim.timings()));
  return 0;
}

}  // namespace

int run_loaded_scenario(const Scenario& scenario, const RunOptions& options) {
  return with_dimension(scenario, [&]<int D>() { return run_scenario<D>(scenario, options); });
}

int run_command(const RunOptions& options) {
  return run_loaded_scenario(load_with_overrides(options), options);
}

}  // namespace macromd
