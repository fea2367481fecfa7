// `macromd check`: validates a scenario without running it, and says what a run would be:
// particles per body, the box, the pair table, the memory the engine holds, and the time per
// step measured on a short trial run of the real system.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>

#include "macromd/app/commands.hpp"
#include "macromd/app/distributed_run.hpp"
#include "macromd/app/memory_estimate.hpp"
#include "macromd/app/outputs.hpp"
#include "macromd/app/progress.hpp"
#include "macromd/app/scenario_loading.hpp"
#include "macromd/setup/build_model.hpp"
#include "macromd/setup/scenario_units.hpp"
#include "macromd/setup/step_operations.hpp"

namespace macromd {
namespace {

template <int D>
std::size_t engine_bytes(const Simulation<D>& sim) {
  const auto& p = sim.system().particles;
  const auto& list = sim.neighbors();
  const std::size_t all = p.size(), owned = p.n_local();
  // Per particle and ghost: x, v, species, id, group; per owned: f, pe, virial, image; the
  // neighbour list's table, positions at the last build and cell grid.
  std::size_t bytes = all * (2 * D * sizeof(double) + sizeof(int) * 2 + sizeof(std::int64_t));
  bytes += owned * ((D + 1 + kSymComponents<D>)*sizeof(double) + D * sizeof(int));
  bytes += list.bytes();
  return bytes;
}

// The decomposition a run on `ranks` ranks would have: its grid, each sub-domain and how many
// particles start in it (the table for up to 64 ranks), and the imbalance max/mean.
template <int D>
void print_decomposition(const System<D>& system, double skin, int ranks,
                         const std::string& processors) {
  const std::array<int, D> dims = processor_dims(system, skin, ranks, processors);
  const double range = system.pairs.max_cutoff() + skin;
  const ProcessorGrid<D> grid = make_processor_grid<D>(system.box, dims, 0, range);
  std::vector<std::int64_t> count(ranks, 0);
  const auto& p = system.particles;
  for (std::size_t i = 0; i < p.n_local(); ++i) ++count[grid.owner_of(p.position(i))];
  std::string size;
  for (int d = 0; d < D; ++d)
    size += fmt::format("{}{:.6g}", d ? " x " : "", system.box.length(d) / dims[d]);
  fmt::print("processor grid for {} ranks: {} (sub-domains {}, cutoff + skin {})\n", ranks,
             format_dims<D>(dims), size, range);
  const std::int64_t most = *std::max_element(count.begin(), count.end());
  const std::int64_t least = *std::min_element(count.begin(), count.end());
  const double mean = static_cast<double>(p.n_local()) / ranks;
  fmt::print("particles per rank: min {}, max {}, mean {:.6g}, imbalance max/mean {:.3f}\n", least,
             most, mean, mean > 0 ? most / mean : 1.0);
  if (ranks > 64) return;
  fmt::print("  {:>5} {:>12} {:>12}\n", "rank", "grid cell", "particles");
  for (int r = 0; r < ranks; ++r) {
    const std::array<int, D> c = grid.coords_of(r);
    std::string cell;
    for (int d = 0; d < D; ++d) cell += fmt::format("{}{}", d ? "," : "", c[d]);
    fmt::print("  {:>5} {:>12} {:>12}\n", r, "(" + cell + ")", count[r]);
  }
}

template <int D>
int check_scenario(const Scenario& scenario, const CommonOptions& options, int ranks,
                   const std::string& processors) {
  validate_outputs(scenario);
  const MemoryEstimate estimate = estimate_memory<D>(scenario);
  const std::optional<MemoryLimit> limit = memory_limit(options.max_memory);
  require_memory(estimate, limit);
  const std::optional<UnitsReport> units = scenario_units(scenario);
  Model<D> model = build_model<D>(scenario);
  const System<D>& system = model.system;
  fmt::print("scenario {} ('{}'): {}D, seed {}, timestep {}\n", scenario.file,
             scenario.simulation.name, D, scenario.simulation.seed, scenario.simulation.timestep);
  std::string lo, hi, boundary;
  for (int d = 0; d < D; ++d) {
    lo += fmt::format("{}{}", d ? ", " : "", system.box.lo[d]);
    hi += fmt::format("{}{}", d ? ", " : "", system.box.hi[d]);
    boundary +=
        fmt::format("{}{} {}", d ? ", " : "", kAxisName[d], to_string(system.box.boundary[d]));
  }
  fmt::print("box: [{}] to [{}] ({})\n", lo, hi, boundary);
  if (units)
    fmt::print("units: sigma = {}, tau = {}, v_T = {} (macromd units shows all)\n",
               format_si(units->units.sigma, "m"), format_si(units->units.time(), "s"),
               format_si(units->units.velocity(), "m/s"));
  fmt::print("bodies:\n");
  std::size_t total = 0, bonds = 0;
  for (const BodyReport& b : model.bodies) {
    fmt::print("  {:<20} {:<6} {:>10} particles{}\n", b.name, b.role, b.particles,
               b.bonds > 0 ? fmt::format(", {} bonds", b.bonds) : "");
    total += b.particles;
    bonds += b.bonds;
  }
  fmt::print("  {:<27} {:>10} particles, {} bonds\n", "total", total, bonds);
  for (const Wall& w : system.walls)
    fmt::print("wall {}: {} plane {} = {} (side {}){}\n", w.name,
               scenario.walls[&w - system.walls.data()].kind, kAxisName[w.axis], w.position,
               scenario.walls[&w - system.walls.data()].side,
               w.velocity != 0.0 ? fmt::format(", moving at {}", w.velocity) : "");
  for (const Explosion<D>& e : model.explosions)
    fmt::print("explosion {}: {} energy {} at t = {} ({} free particles in the region now)\n",
               e.name, e.mode == ExplosionMode::kRadial ? "radial" : "thermal", e.energy, e.time,
               explosion_members(system, e).size());
  fmt::print("pair table:\n  {:<12} {:<12} {:>10} {:>10} {:>10}\n", "species", "species", "epsilon",
             "sigma", "cutoff");
  const PairTable& pairs = system.pairs;
  for (int a = 0; a < pairs.size(); ++a)
    for (int b = a; b < pairs.size(); ++b)
      fmt::print("  {:<12} {:<12} {:>10.6g} {:>10.6g} {:>10.6g}\n", pairs.species()[a].name,
                 pairs.species()[b].name, pairs(a, b).epsilon, pairs(a, b).sigma,
                 pairs(a, b).cutoff);

  if (ranks > 0) print_decomposition(system, model.settings.skin, ranks, processors);

  Simulation<D> sim = make_simulation(std::move(model), scenario);
  // Each stage as its step operations describe their settings in it.
  fmt::print("stages:\n");
  for (std::size_t k = 0; k < scenario.stages.size(); ++k) {
    const StageSection& s = scenario.stages[k];
    std::string settings;
    for (const auto& op : sim.operations()) settings += op->describe_stage(k);
    fmt::print("  {:<20} {:>10} steps ({:.6g} tau){}\n", s.name, s.steps,
               s.steps * scenario.simulation.timestep, settings);
  }
  prepare_from_scenario(sim, scenario);
  const std::size_t bytes = engine_bytes(sim);
  fmt::print("memory: {:.1f} MB in the engine ({} ghosts, longest neighbour row {})\n", bytes / 1e6,
             sim.system().particles.n_ghost(), sim.neighbors().longest_row());
  fmt::print(
      "memory estimated before building: {} at the peak{}\n", format_bytes(estimate.total()),
      limit ? fmt::format(", {} available ({})", format_bytes(limit->bytes), limit->source) : "");
  const std::int64_t trial =
      std::min<std::int64_t>(20, std::max<std::int64_t>(scenario.total_steps(), 1));
  const auto start = std::chrono::steady_clock::now();
  sim.begin_stage(0);  // the trial runs with the first stage's settings
  sim.run(trial);
  const double per_step =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / trial;
  fmt::print("time per step: {:.3g} ms (measured over {} steps on {} thread(s)); whole run ~{}\n",
             per_step * 1e3, trial, omp_get_max_threads(),
             format_duration(per_step * scenario.total_steps()));
  const CheckpointSettings& c = scenario.output.checkpoint;
  std::vector<std::string> when;
  if (c.every > 0) when.push_back(fmt::format("every {} steps", c.every));
  if (c.minutes > 0) when.push_back(fmt::format("every {} minutes", c.minutes));
  when.push_back("at SIGINT/SIGTERM");
  std::string joined;
  for (const std::string& w : when) joined += (joined.empty() ? "" : ", ") + w;
  fmt::print("checkpoints: {}, the newest {} kept (macromd resume continues from them)\n", joined,
             c.keep);
  fmt::print("ok\n");
  return 0;
}

}  // namespace

int check_command(const CommonOptions& options, int ranks, const std::string& processors) {
  const Scenario scenario = load_with_overrides(options);
  return with_dimension(
      scenario, [&]<int D>() { return check_scenario<D>(scenario, options, ranks, processors); });
}

}  // namespace macromd
