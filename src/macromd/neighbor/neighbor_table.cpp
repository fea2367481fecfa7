#include "macromd/neighbor/neighbor_table.hpp"

#include <algorithm>
#include <limits>

namespace macromd {

void NeighborTable::reset(std::size_t n_owned) {
  count_.assign(n_owned, 0);
  const std::size_t n_blocks = (n_owned + kLanes - 1) / kLanes;
  blocks_.assign(n_blocks, RowBlock{});
  // Chunks keep their arrays (and capacity) from the last build: the next one is about as big.
  chunks_.resize((n_blocks + kChunkBlocks - 1) / kChunkBlocks);
}

std::uint32_t NeighborTable::neighbor(std::size_t i, std::size_t m) const {
  const std::size_t b = i / kLanes;
  const std::size_t at = m * kLanes + i % kLanes;
  if (blocks_[b].wide) return wide_rows(b)[at];
  return blocks_[b].base + compact_rows(b)[at];
}

std::size_t NeighborTable::bytes() const {
  std::size_t total = count_.capacity() * sizeof(std::uint32_t) +
                      blocks_.capacity() * sizeof(RowBlock) + chunks_.capacity() * sizeof(Chunk);
  for (const Chunk& c : chunks_)
    total +=
        c.compact.capacity() * sizeof(std::uint16_t) + c.wide.capacity() * sizeof(std::uint32_t);
  return total;
}

void NeighborTable::ChunkBuilder::clear() {
  compact_.clear();
  wide_.clear();
}

void NeighborTable::ChunkBuilder::add_block(
    NeighborTable& table, std::size_t b, const std::array<std::vector<std::uint32_t>, kLanes>& rows,
    std::size_t lanes, std::uint32_t pad) {
  const std::size_t first = b * kLanes;
  std::size_t length = 0;
  std::uint32_t lo = static_cast<std::uint32_t>(first);
  std::uint32_t hi = static_cast<std::uint32_t>(first + lanes - 1);
  for (std::size_t k = 0; k < lanes; ++k) {
    const std::vector<std::uint32_t>& row = rows[k];
    table.count_[first + k] = static_cast<std::uint32_t>(row.size());
    length = std::max(length, row.size());
    for (const std::uint32_t j : row) {
      lo = std::min(lo, j);
      hi = std::max(hi, j);
    }
  }
  const bool wide = hi - lo > std::numeric_limits<std::uint16_t>::max();
  RowBlock& block = table.blocks_[b];
  block.base = lo;
  block.length = static_cast<std::uint32_t>(length);
  block.wide = wide ? 1 : 0;
  if (wide) {
    block.start = static_cast<std::uint32_t>(wide_.size());
    wide_.resize(wide_.size() + length * kLanes, pad);
    std::uint32_t* out = wide_.data() + block.start;
    for (std::size_t k = 0; k < lanes; ++k)
      for (std::size_t m = 0; m < rows[k].size(); ++m) out[m * kLanes + k] = rows[k][m];
  } else {
    // Compact rows are padded with offset 0 (the particle at `base`), masked by count.
    block.start = static_cast<std::uint32_t>(compact_.size());
    compact_.resize(compact_.size() + length * kLanes, 0);
    std::uint16_t* out = compact_.data() + block.start;
    for (std::size_t k = 0; k < lanes; ++k)
      for (std::size_t m = 0; m < rows[k].size(); ++m)
        out[m * kLanes + k] = static_cast<std::uint16_t>(rows[k][m] - lo);
  }
}

void NeighborTable::ChunkBuilder::store(NeighborTable& table, std::size_t chunk) const {
  // assign() reallocates to exactly the size when the old capacity is too small, where growing
  // by push_back could leave up to twice the size allocated.
  Chunk& c = table.chunks_[chunk];
  c.compact.assign(compact_.begin(), compact_.end());
  c.wide.assign(wide_.begin(), wide_.end());
}

}  // namespace macromd
