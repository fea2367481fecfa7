#pragma once
// The rows of a neighbour list (neighbor/neighbor_list.hpp), stored lean.
//
// Owned particles are taken in blocks of kLanes consecutive indices. A block's rows are stored
// lane-interleaved, so that a force loop handles kLanes particles per SIMD vector: the m-th
// neighbour of lane k is entry m * kLanes + k of the block, for m < length (the block's longest
// row). Each block is as long as its own longest row, not the longest of the whole list, so the
// table follows the density where it is (a dense slab and an empty gap cost what they hold).
//
// Entries are 16-bit offsets from the block's base index (neighbour = base + entry) when all the
// block's partners lie within 65536 indices of its lowest one. The domain step sorts the owned
// particles by cell, so a block's partners are its own cell's and its neighbour cells' particles:
// in 2D within about two rows of cells, in 3D within about one plane (a 3D box of 1e6 particles
// at liquid density still fits). Other blocks (partners among the ghosts, which come after every
// owned particle, or planes too large for the window) keep 32-bit indices ("wide" blocks).
//
// Rows shorter than their block's length are padded; a padded entry is a valid particle index
// but no neighbour: entry m of lane k is a neighbour only when m < count(i). Loops mask by count.
//
// Blocks are grouped in chunks of kChunkBlocks, each stored in its own arrays of exactly its
// size: a chunk is filled by one thread, which cannot know where its entries would start in one
// shared array before the earlier chunks are done.
#include <array>
#include <cstdint>
#include <vector>

namespace macromd {

inline constexpr std::size_t kLanes = 8;

// One block of kLanes consecutive owned particles: where its rows are and how to read them.
struct RowBlock {
  std::uint32_t base = 0;    // compact entries: neighbour index = base + entry
  std::uint32_t start = 0;   // first entry of the block in its chunk's compact or wide entries
  std::uint32_t length = 0;  // entries per lane: the block's longest row
  std::uint32_t wide = 0;    // 1: the entries are 32-bit particle indices
};

class NeighborTable {
 public:
  static constexpr std::size_t kChunkBlocks = 64;

  // Sizes the table for `n_owned` particles; the rows are then stored chunk by chunk.
  void reset(std::size_t n_owned);

  [[nodiscard]] std::size_t size() const { return count_.size(); }
  [[nodiscard]] std::size_t blocks() const { return blocks_.size(); }
  [[nodiscard]] std::size_t chunks() const { return chunks_.size(); }
  [[nodiscard]] const RowBlock& block(std::size_t b) const { return blocks_[b]; }
  [[nodiscard]] const std::uint16_t* compact_rows(std::size_t b) const {
    return chunks_[b / kChunkBlocks].compact.data() + blocks_[b].start;
  }
  [[nodiscard]] const std::uint32_t* wide_rows(std::size_t b) const {
    return chunks_[b / kChunkBlocks].wide.data() + blocks_[b].start;
  }
  // Number of neighbours of each owned particle.
  [[nodiscard]] const std::uint32_t* counts() const { return count_.data(); }
  [[nodiscard]] std::uint32_t count(std::size_t i) const { return count_[i]; }
  // The m-th neighbour of owned particle i (m < count(i)).
  [[nodiscard]] std::uint32_t neighbor(std::size_t i, std::size_t m) const;
  // Bytes held (capacities, not sizes): what the table costs in memory.
  [[nodiscard]] std::size_t bytes() const;

  // Assembles the blocks of one chunk on one thread, then stores them in the table at once.
  class ChunkBuilder {
   public:
    void clear();
    // Block b from its lanes' rows (rows[k] for lane k < lanes): sets the counts of its
    // particles and its descriptor. `pad` is the index wide rows are padded with.
    void add_block(NeighborTable& table, std::size_t b,
                   const std::array<std::vector<std::uint32_t>, kLanes>& rows, std::size_t lanes,
                   std::uint32_t pad);
    // Stores the blocks added since clear() as chunk `chunk`.
    void store(NeighborTable& table, std::size_t chunk) const;

   private:
    std::vector<std::uint16_t> compact_;
    std::vector<std::uint32_t> wide_;
  };

 private:
  struct Chunk {
    std::vector<std::uint16_t> compact;
    std::vector<std::uint32_t> wide;
  };
  std::vector<std::uint32_t> count_;
  std::vector<RowBlock> blocks_;
  std::vector<Chunk> chunks_;
};

}  // namespace macromd
