#include "macromd/app/distributed_run.hpp"

#include <fmt/format.h>

#include "macromd/core/error.hpp"

namespace macromd {
namespace {

InputError not_distributed(const std::string& what) {
  return InputError(
      fmt::format("this scenario uses {}, which runs over several MPI ranks cannot do yet "
                  "(docs/engine.md, Distributed runs)",
                  what),
      {}, "run it on one rank: without mpirun, or with mpirun -np 1");
}

}  // namespace

template <int D>
void require_distributable(const Simulation<D>& sim) {
  const System<D>& system = sim.system();
  if (!system.bonds.empty())
    throw not_distributed(fmt::format("bonds ({} springs)", system.bonds.size()));
  if (!system.walls.empty())
    throw not_distributed(fmt::format("analytic walls ('{}')", system.walls.front().name));
  for (const Group<D>& g : system.groups)
    if (g.motion != Motion::kFree)
      throw not_distributed(fmt::format(
          "a {} group ('{}')", g.motion == Motion::kFixed ? "fixed" : "kinematic", g.name));
  for (const auto& op : sim.operations()) {
    // Langevin forces are per particle and keyed by id; the tools' books have nothing to keep
    // without fixed or kinematic groups. Everything else needs sums over all ranks.
    if (op->name() == "langevin" || op->name() == "tools") continue;
    const std::string name(op->name());
    throw not_distributed(name == "velocity_rescale" ? std::string("a rescaling thermostat")
                          : name == "explosions"     ? std::string("explosions")
                          : name == "damage"         ? std::string("damage or fragment outputs")
                                             : fmt::format("the step operation '{}'", name));
  }
}

template <int D>
std::array<int, D> processor_dims(const System<D>& system, double skin, int ranks,
                                  const std::string& processors) {
  const double range = system.pairs.max_cutoff() + skin;
  if (processors.empty()) return choose_processor_dims<D>(ranks, system.box, range);
  const std::array<int, D> dims = parse_processor_dims<D>(processors);
  int product = 1;
  for (const int p : dims) product *= p;
  if (product != ranks)
    throw InputError(fmt::format("--processors {} has {} ranks, but the run has {}", processors,
                                 product, ranks));
  (void)make_processor_grid<D>(system.box, dims, 0, range);  // throws if too narrow
  return dims;
}

template <int D>
ProcessorGrid<D> distribute_simulation(Simulation<D>& sim, const Communicator& comm,
                                       const std::string& processors) {
  require_distributable(sim);
  const std::array<int, D> dims =
      processor_dims(sim.system(), sim.settings().skin, comm.size(), processors);
  const double range = sim.system().pairs.max_cutoff() + sim.settings().skin;
  ProcessorGrid<D> grid = make_processor_grid<D>(sim.system().box, dims, comm.rank(), range);
  sim.distribute(comm, grid);
  return grid;
}

template void require_distributable<2>(const Simulation<2>&);
template void require_distributable<3>(const Simulation<3>&);
template std::array<int, 2> processor_dims<2>(const System<2>&, double, int, const std::string&);
template std::array<int, 3> processor_dims<3>(const System<3>&, double, int, const std::string&);
template ProcessorGrid<2> distribute_simulation<2>(Simulation<2>&, const Communicator&,
                                                   const std::string&);
template ProcessorGrid<3> distribute_simulation<3>(Simulation<3>&, const Communicator&,
                                                   const std::string&);

}  // namespace macromd
