#pragma once
// Ghosts from neighbouring ranks (the halo step, domain/halo_exchange.hpp), built axis by axis
// as in LAMMPS's Comm::borders: along axis d, every particle this rank has so far (owned, and
// ghosts received along earlier axes, which makes the edge and corner images) within `width`
// of its lower sub-domain face is sent to the rank below, and likewise up; what arrives is
// appended as ghosts. A message that crosses a periodic face of the box carries positions
// shifted by one box length. An axis with one rank is done locally, as PeriodicHalo does it:
// with one rank on every axis the ghosts are the serial ones (in another order).
//
// Each message of the build is a swap, remembered with the indices it sent, so that update()
// (every step between builds, LAMMPS's forward communication) sends the same particles' new
// positions and velocities, in the same order, into the same ghost slots.
#include <cstdint>
#include <vector>

#include "macromd/domain/halo_exchange.hpp"
#include "macromd/parallel/communicator.hpp"
#include "macromd/parallel/processor_grid.hpp"

namespace macromd {

template <int D>
class RankHalo final : public HaloExchange<D> {
 public:
  RankHalo(const Communicator& comm, ProcessorGrid<D> grid) : comm_(comm), grid_(std::move(grid)) {}

  // `box` must be the grid's box; width must not exceed a cut sub-domain's width.
  void build(Particles<D>& particles, const Box<D>& box, double width) override;
  void update(Particles<D>& particles) const override;
  [[nodiscard]] std::size_t size() const override { return ghosts_; }
  // The grid's faces moved (the load balance): the next build() uses the new sub-domain.
  void set_grid(const ProcessorGrid<D>& grid) { grid_ = grid; }

 private:
  struct Swap {
    int axis = 0;
    double shift = 0.0;               // added to the sent positions along axis
    int dest = -1, source = -1;       // ranks (-1: none)
    std::vector<std::uint32_t> send;  // indices sent
    std::size_t first = 0;            // index of the first ghost received
    std::size_t received = 0;
  };
  void add_swap(Particles<D>& particles, int axis, int dir, std::size_t n_before, double width);

  const Communicator& comm_;
  ProcessorGrid<D> grid_;
  std::vector<Swap> swaps_;
  std::size_t ghosts_ = 0;
  mutable std::vector<double> out_, in_;  // update()'s message buffers
};

}  // namespace macromd
