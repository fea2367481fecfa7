#pragma once
// The linked-cell method (paper ref. [25, 26]): space is cut into cells at least one
// interaction range wide, so a particle's partners lie in its own cell or the 3^D - 1 around it.
// Instead of linked lists the particles of each cell are stored contiguously (a counting sort),
// which gives the same search with unit-stride memory.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "macromd/core/box.hpp"
#include "macromd/core/vec.hpp"

namespace macromd {

template <int D>
class CellGrid {
 public:
  // Covers [lo, hi] with cells no narrower than `min_cell` (at least one per axis).
  void define(const Vec<D>& lo, const Vec<D>& hi, double min_cell);

  // The grid of a box for interactions of `range`: cells no narrower than range, reaching range
  // beyond periodic faces (where ghosts lie); on other axes particles stay in the box (open
  // ones are removed, reflecting ones mirrored back). The domain's sort and the neighbour list
  // use the same grid.
  void define_for(const Box<D>& box, double range);

  // Bins the first `n` points of columns x (clamped into the grid), in index order.
  void bin(const std::array<std::vector<double>, D>& x, std::size_t n);

  [[nodiscard]] int cells_along(int axis) const { return dims_[axis]; }
  [[nodiscard]] std::size_t cell_count() const { return cell_start_.size() - 1; }
  [[nodiscard]] std::size_t cell_of(const Vec<D>& r) const;
  [[nodiscard]] std::array<int, D> coords_of(std::size_t cell) const;
  [[nodiscard]] std::size_t index_of(const std::array<int, D>& c) const;
  // Particle indices in `cell`, in increasing index order.
  [[nodiscard]] std::span<const std::uint32_t> members(std::size_t cell) const {
    return {members_.data() + cell_start_[cell], members_.data() + cell_start_[cell + 1]};
  }
  // Every binned particle, cell after cell (each cell's in increasing index order): the order
  // of a sort by cell.
  [[nodiscard]] std::span<const std::uint32_t> members_in_cell_order() const { return members_; }
  // Cell of each binned particle.
  [[nodiscard]] std::span<const std::uint32_t> cell_index() const { return cell_index_; }
  // Bytes held (capacities).
  [[nodiscard]] std::size_t bytes() const {
    return (cell_start_.capacity() + members_.capacity() + cell_index_.capacity()) *
           sizeof(std::uint32_t);
  }

 private:
  Vec<D> lo_{};
  Vec<D> inv_size_{};
  std::array<int, D> dims_{};
  std::vector<std::uint32_t> cell_start_{0};
  std::vector<std::uint32_t> members_;
  std::vector<std::uint32_t> cell_index_;
};

}  // namespace macromd
