// The `macromd` command line. Errors a user made are printed as `file:line:column: message`
// and exit with status 2; a run that fails exits with 1.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "macromd/app/commands.hpp"
#include "macromd/app/compare_command.hpp"
#include "macromd/app/keys_command.hpp"
#include "macromd/app/stop_signals.hpp"
#include "macromd/app/sweep_command.hpp"
#include "macromd/app/thread_policy.hpp"
#include "macromd/app/view/view_command.hpp"
#include "macromd/core/error.hpp"
#include "macromd/engine/simulation.hpp"
#include "macromd/force/lennard_jones.hpp"
#include "macromd/force/pair_force.hpp"
#include "macromd/io/thermo_log.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/scene/liquid.hpp"
#include "macromd/version.hpp"

namespace {

using namespace macromd;

// The built-in demo: a 2D Lennard-Jones liquid (the reference workload) printing its thermo table.
int run_demo(int cells, std::int64_t steps, std::int64_t interval) {
  LiquidSpec spec;
  spec.cells = cells;
  System<2> system = make_lattice_liquid<2>(spec);
  ForceField<2> forces;
  forces.add(std::make_unique<PairForce<2, LennardJones>>(system.pairs));
  const std::size_t n = system.particles.n_local();
  Simulation<2> sim(std::move(system), std::move(forces), EngineSettings{});
  sim.add_observer(std::make_unique<ThermoLog<2>>(interval, "", &std::cout));
  fmt::print("2D Lennard-Jones liquid: {} particles, density {}, T {}, {} steps of dt 0.005\n", n,
             spec.density, spec.temperature, steps);
  sim.setup();
  sim.run(steps);
  sim.finish();
  fmt::print("neighbour-list rebuilds: {}\n", sim.neighbors().rebuilds());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  apply_thread_policy(argv);  // may execute macromd again, with OMP_WAIT_POLICY=PASSIVE
  // Under mpirun or srun, MPI starts here (after that execution, which must precede it); errors
  // every rank finds alike are told by rank 0.
  const MpiSession mpi(argc, argv);
  const bool speaks = Communicator::world().root();
  ignore_file_size_signal();  // a file-size limit becomes a write error naming the file
  CLI::App app{"macromd: macro-scale molecular dynamics with quasi-particles"};
  app.set_version_flag("--version", fmt::format("macromd {} ({})", kVersion, kGitCommit));
  app.require_subcommand(1);

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  RunOptions run;
  run.command_line = command_line;
  CLI::App* run_cmd = app.add_subcommand("run", "run a scenario into a run directory");
  CommonOptions check;
  CLI::App* check_cmd =
      app.add_subcommand("check", "validate a scenario and report what a run would be");
  CommonOptions init;
  std::string init_out;
  CLI::App* init_cmd =
      app.add_subcommand("init", "write a scenario's initial configuration (extended XYZ)");
  for (auto [cmd, opts] : {std::pair{run_cmd, static_cast<CommonOptions*>(&run)},
                           std::pair{check_cmd, &check}, std::pair{init_cmd, &init}}) {
    cmd->add_option("scenario", opts->scenario, "scenario file (TOML, see docs/scenario.md)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--set", opts->sets,
                    "override a scenario key, e.g. --set body.tool.velocity=[0,-0.5] (repeatable)")
        ->take_all()
        ->allow_extra_args(false);
    cmd->add_option("--threads", opts->threads, "OpenMP threads (default: all cores)")
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--max-memory", opts->max_memory,
                    "memory the run may use, e.g. 8G (default: MemAvailable or the cgroup limit)");
  }
  run_cmd->add_option("--out", run.out, "run directory (default runs/<simulation.name>)");
  run_cmd->add_flag("--force", run.force,
                    "replace an existing run directory that macromd made and no live run holds "
                    "(a folder of yours is never deleted)");
  run_cmd->add_flag("--quiet", run.quiet, "print nothing but errors");
  run_cmd->add_option("--processors", run.processors,
                      "processor grid of a run on several MPI ranks, PxQ or PxQxR (default: the "
                      "grid of least halo surface)");
  run_cmd
      ->add_option("--balance", run.balance_every,
                   "on several MPI ranks: move the sub-domain borders so that the ranks share the "
                   "particles and pairs evenly, at the start and then every K steps (default: "
                   "never, equal sub-domains)")
      ->check(CLI::NonNegativeNumber);
  int check_ranks = 0;
  std::string check_processors;
  check_cmd
      ->add_option("--ranks", check_ranks,
                   "also show the processor grid and particles per rank for this many MPI ranks")
      ->check(CLI::Range(1, 1 << 20));
  check_cmd->add_option("--processors", check_processors,
                        "processor grid for --ranks, PxQ or PxQxR (default: least halo surface)");
  init_cmd->add_option("--out", init_out, "output file (.extxyz)")->required();

  ResumeOptions resume;
  resume.command_line = command_line;
  CLI::App* resume_cmd = app.add_subcommand(
      "resume", "continue a stopped or killed run from its newest valid checkpoint");
  resume_cmd->add_option("run_dir", resume.run_dir, "run directory written by macromd run")
      ->required()
      ->check(CLI::ExistingDirectory);
  resume_cmd->add_option("--threads", resume.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  resume_cmd->add_option("--max-memory", resume.max_memory,
                         "memory the run may use, e.g. 8G (default: MemAvailable or the cgroup "
                         "limit)");
  resume_cmd->add_flag("--quiet", resume.quiet, "print nothing but errors");
  resume_cmd->add_option("--processors", resume.processors,
                         "processor grid of a resume on several MPI ranks, PxQ or PxQxR "
                         "(default: the grid of least halo surface; any number of ranks resumes "
                         "a checkpoint written on any number)");

  CommonOptions units;
  std::vector<double> unit_sizes;
  CLI::App* units_cmd = app.add_subcommand(
      "units", "print what a scenario's reduced units are in SI ([units], docs/units.md)");
  units_cmd->add_option("scenario", units.scenario, "scenario file (TOML, see docs/scenario.md)")
      ->required()
      ->check(CLI::ExistingFile);
  units_cmd->add_option("--set", units.sets, "override a scenario key (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  units_cmd
      ->add_option("--sizes", unit_sizes,
                   "particle counts for the scaling table (default: N/4, N, 4N, 16N)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);

  RenderOptions render;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "draw PNG frames of a finished run from its trajectory (docs/rendering.md)");
  render_cmd->add_option("run_dir", render.run_dir, "run directory written by macromd run")
      ->required();
  auto* frame_opt = render_cmd->add_option(
      "--frame", render.frame, "the N-th frame of the trajectory, from 0 (default: the last)");
  render_cmd->add_flag("--all", render.all, "every frame, and movie.mp4 if ffmpeg is installed")
      ->excludes(frame_opt);
  render_cmd->add_option("--color-by", render.color_by,
                         "species, group or a per-particle column of the trajectory");
  render_cmd->add_option("--size", render.size, "WIDTHxHEIGHT in pixels, e.g. 1280x720");
  render_cmd->add_option("--colormap", render.colormap, "viridis, magma or diverging");
  render_cmd->add_option("--range", render.range, "MIN,MAX of the colour bar")->delimiter(',');
  render_cmd->add_option("--out", render.out, "folder of the frames (default RUN_DIR/render)");
  render_cmd->add_flag("--no-movie", render.no_movie, "with --all: frames only");

  CompareOptions compare;
  double compare_time = 0.0;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "L1/L2/Linf differences of two runs' fields on a common scaled grid");
  compare_cmd->add_option("run_a", compare.run_a, "first run directory")->required();
  compare_cmd->add_option("run_b", compare.run_b, "second run directory")->required();
  compare_cmd->add_option("--field", compare.fields, "compare only this field (repeatable)")
      ->allow_extra_args(false);
  CLI::Option* time_opt = compare_cmd->add_option(
      "--time", compare_time, "use each run's window nearest this time (default: the last)");
  compare_cmd->add_option("--name", compare.name, "field output name (default: fields)");
  compare_cmd->add_option("--csv", compare.csv, "also write the table to this CSV file");

  SweepOptions sweep;
  sweep.command_line = command_line;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "run a scenario over a list of values and tabulate the field convergence");
  sweep_cmd->add_option("scenario", sweep.scenario, "scenario file (TOML, see docs/scenario.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sweep_cmd
      ->add_option("--set-list", sweep.set_lists,
                   "key=v1,v2,... one run per value; several lists are zipped (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  sweep_cmd->add_option("--series", sweep.series,
                        "run the scenario's own [[sweep]] of this name instead of --set-list");
  sweep_cmd->add_option("--set", sweep.sets, "override a scenario key for every run (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  sweep_cmd->add_option("--replicas", sweep.replicas,
                        "K runs per value with seeds seed, seed+1, ... (mean and std maps)");
  sweep_cmd->add_option("--out", sweep.out, "sweep directory (default runs/<name>-sweep)");
  sweep_cmd->add_option("--name", sweep.name,
                        "field output compared (default: fields, or the only one)");
  sweep_cmd->add_option("--threads", sweep.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  sweep_cmd->add_flag(
      "--force", sweep.force,
      "replace an existing sweep directory that macromd made (with its sweep.json)");

  FromLammpsOptions from_lammps;
  CLI::App* from_lammps_cmd = app.add_subcommand(
      "from-lammps", "translate a LAMMPS input script into a scenario (docs/from-lammps.md)");
  from_lammps_cmd->add_option("input", from_lammps.input, "LAMMPS input script")
      ->required()
      ->check(CLI::ExistingFile);
  from_lammps_cmd->add_option("--out", from_lammps.out, "scenario file (default: standard output)");
  from_lammps_cmd
      ->add_option("--var", from_lammps.variables, "NAME=VALUE, as LAMMPS's -var (repeatable)")
      ->allow_extra_args(false);
  from_lammps_cmd->add_flag("--statistical", from_lammps.statistical,
                            "accept a statistically equivalent start for velocity create");
  std::string keys_prefix;
  CLI::App* keys_cmd = app.add_subcommand(
      "keys", "list the scenario keys: type, range, default, meaning (docs/scenario.md)");
  keys_cmd->add_option("prefix", keys_prefix,
                       "only keys whose path starts with this (output.image)");
  ViewCommandOptions view;
  CLI::App* view_cmd = app.add_subcommand(
      "view", "browse a run (particles, fields, thermo) or edit a scenario in the browser");
  view_cmd->add_option("target", view.target,
                       "run directory or scenario file (default: the current directory)");
  view_cmd->add_option("--port", view.port, "TCP port (default 8050; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  view_cmd->add_option("--host", view.host,
                       "address to listen on (default 127.0.0.1; any other needs the URL's token)");

  int cells = 50;
  std::int64_t steps = 1000, interval = 100;
  CLI::App* demo = app.add_subcommand("demo", "run the built-in 2D Lennard-Jones liquid demo");
  demo->add_option("--cells", cells, "hex unit cells per axis (2 particles each)")
      ->check(CLI::Range(2, 100000));
  demo->add_option("--steps", steps, "number of steps")->check(CLI::NonNegativeNumber);
  demo->add_option("--thermo", interval, "thermo interval in steps")->check(CLI::PositiveNumber);

  try {
    app.parse(argc, argv);
    if (Communicator::world().size() > 1 && !*run_cmd && !*resume_cmd)
      throw InputError(fmt::format("only `macromd run` and `macromd resume` run on several MPI "
                                   "ranks ({} here)",
                                   Communicator::world().size()),
                       {},
                       "run other commands without mpirun; `macromd check --ranks N` shows "
                       "the decomposition of N ranks");
    if (*run_cmd) return run_command(run);
    if (*resume_cmd) return resume_command(resume);
    if (*check_cmd) return check_command(check, check_ranks, check_processors);
    if (*init_cmd) return init_command(init, init_out);
    if (*units_cmd) return units_command(units, unit_sizes);
    if (*render_cmd) return render_command(render);
    if (*keys_cmd) return keys_command(keys_prefix);
    if (*demo) return run_demo(cells, steps, interval);
    if (*compare_cmd) {
      if (*time_opt) compare.time = compare_time;
      return compare_command(compare);
    }
    if (*sweep_cmd) return sweep_command(sweep);
    if (*from_lammps_cmd) return from_lammps_command(from_lammps);
    if (*view_cmd) return view_command(view);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const InputError& e) {
    std::cout.flush();
    std::fflush(stdout);
    if (speaks) std::cerr << "error: " << e.formatted() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cout.flush();
    std::fflush(stdout);
    if (speaks) std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
