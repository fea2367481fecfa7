#pragma once
// What a run will hold in memory at its peak, estimated from the scenario before anything is
// built, and the guard that refuses (InputError, exit 2) a run that would not fit: `check` and
// `run` call it first, so that a body of 1e10 particles or a profile of 1e12 bins is refused
// with its estimate instead of dying of std::bad_alloc after gigabytes, and before `--force`
// has replaced anything.
//
// The items (bytes, from the sizes of the engine's and the outputs' arrays):
//   particles          N * (columns of x, v, f, per-particle energy and virial, position at the
//                      last neighbour build, the last good state, ids, species, groups), times
//                      1 + the share of periodic ghosts
//   neighbour table    N * rho * V(r_c + skin) * 4 bytes (a full list: every pair twice), with
//                      rho the densest body's number density and V the volume of that sphere
//   cell grid          the box in cells of r_c + skin, 4 bytes each (two arrays)
//   fields, profiles,  per bin of each [[output.field]] grid, [[output.profile]] line and
//   probes             [[output.probe]]: the accumulator and the window handed to the files
//   frame buffers      per trajectory output, one gathered frame and its text (~200 bytes a
//                      particle)
// Imported bodies count what their file holds only once it is read: they are left out here
// (reading them is bounded by the file).
#include <optional>
#include <string>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

struct MemoryItem {
  std::string what;  // "body 'slab' (about 1e+06 particles)", "profile 'p' (1e+12 bins)"
  double bytes = 0.0;
  SourcePosition where;
};

struct MemoryEstimate {
  double particles = 0.0;
  std::vector<MemoryItem> items;
  [[nodiscard]] double total() const;
};

template <int D>
[[nodiscard]] MemoryEstimate estimate_memory(const Scenario& scenario);

struct MemoryLimit {
  double bytes = 0.0;
  std::string source;  // "MemAvailable", "the cgroup limit", "--max-memory"
};

// The memory a run may use: --max-memory when given (`max_memory`: a number of bytes with an
// optional K, M, G or T suffix, powers of 1024), otherwise MemAvailable of /proc/meminfo or the
// room left under the process's cgroup limit (v2 memory.max, v1 memory.limit_in_bytes), the
// lower. nullopt when none is known. A malformed --max-memory is an InputError.
[[nodiscard]] std::optional<MemoryLimit> memory_limit(const std::string& max_memory);

// Throws InputError at the largest item's position when the estimate exceeds the limit.
void require_memory(const MemoryEstimate& estimate, const std::optional<MemoryLimit>& limit);

// "1.5 GB", "320 MB", "12 kB" (powers of 1000, as `free -h --si`).
[[nodiscard]] std::string format_bytes(double bytes);

}  // namespace macromd
