#include "macromd/app/distributed_run.hpp"

#include <fmt/format.h>

#include "macromd/core/error.hpp"

namespace macromd {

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
  const std::array<int, D> dims =
      processor_dims(sim.system(), sim.settings().skin, comm.size(), processors);
  const double range = sim.system().pairs.max_cutoff() + sim.settings().skin;
  ProcessorGrid<D> grid = make_processor_grid<D>(sim.system().box, dims, comm.rank(), range);
  sim.distribute(comm, grid);
  return grid;
}

template std::array<int, 2> processor_dims<2>(const System<2>&, double, int, const std::string&);
template std::array<int, 3> processor_dims<3>(const System<3>&, double, int, const std::string&);
template ProcessorGrid<2> distribute_simulation<2>(Simulation<2>&, const Communicator&,
                                                   const std::string&);
template ProcessorGrid<3> distribute_simulation<3>(Simulation<3>&, const Communicator&,
                                                   const std::string&);

}  // namespace macromd
