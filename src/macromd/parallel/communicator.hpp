#pragma once
// The ranks of a distributed run, and the few collective operations the engine needs. This
// folder is the only place that sees MPI: communicator.cpp alone includes <mpi.h>, and a build
// without MPI (CMake option MACROMD_MPI off) compiles the same calls for one rank, where every
// reduction is the value itself and an exchange with rank 0 is a copy. Everything above it has
// one code path.
//
// MPI is started only when the process was launched by mpirun or srun (MpiSession), so that a
// plain `macromd run` never pays for it and behaves exactly as a serial build.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "macromd/core/rank_sums.hpp"

namespace macromd {

// Whether this build can run on several ranks (MACROMD_MPI).
[[nodiscard]] bool mpi_built();

// Starts MPI in main() when a launcher started this process (OMPI_COMM_WORLD_SIZE, PMIX_RANK,
// PMI_RANK or PMI_SIZE is set); ends it when destroyed. Without a launcher, or without MPI in
// the build, it does nothing and the run has one rank.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

 private:
  bool started_ = false;
};

class Communicator final : public RankSums {
 public:
  // Every rank of the run (MPI_COMM_WORLD while MPI runs; else one rank).
  [[nodiscard]] static const Communicator& world();

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool root() const { return rank_ == 0; }

  // True on every rank if `local` is true on any.
  [[nodiscard]] bool any(bool local) const;
  // Sum over the ranks (integers: exact, so the order does not matter).
  [[nodiscard]] std::int64_t sum(std::int64_t local) const;
  // Element-wise sum over the ranks, in place (integers: exact, in any order).
  void sum_in_place(std::span<std::int64_t> values) const;
  // Element-wise maximum over the ranks, in place.
  void max_in_place(std::span<std::int64_t> values) const;
  // The smallest value over the ranks.
  [[nodiscard]] int min(int local) const;
  // RankSums: each value summed over the ranks, rank 0's part first, then rank 1's, ... , on
  // every rank, so that every rank has the same bits whatever the timing (MPI_Allreduce may
  // add in any order).
  void sum(std::span<double> values) const override;
  [[nodiscard]] bool single() const override { return size_ == 1; }

  // Sends `out` to rank `dest` while receiving from rank `source` (-1: nobody, which sends or
  // receives nothing). `in` is resized to what arrives; the sizes travel first.
  void exchange(std::span<const std::byte> out, int dest, std::vector<std::byte>& in,
                int source) const;
  // As exchange(), when `in` is already sized to what will arrive (the halo's updates).
  void exchange_sized(std::span<const std::byte> out, int dest, std::span<std::byte> in,
                      int source) const;
  // Each rank's bytes, in rank order, on rank 0 (empty elsewhere).
  [[nodiscard]] std::vector<std::vector<std::byte>> gather(std::span<const std::byte> mine) const;
  // Each rank's bytes, in rank order, on every rank (small messages: a few per rebuild).
  [[nodiscard]] std::vector<std::vector<std::byte>> all_gather(
      std::span<const std::byte> mine) const;
  // Rank `from`'s bytes on every rank.
  void broadcast(std::vector<std::byte>& bytes, int from) const;
  // Ends every rank of the run at once (MPI_Abort) with `code`; without MPI, std::exit(code).
  [[noreturn]] void abort(int code) const;

 private:
  Communicator() = default;
  static Communicator& world_instance();
  int rank_ = 0;
  int size_ = 1;
  friend class MpiSession;
};

// Byte views of vectors of trivially copyable records (particles in flight).
template <typename T>
[[nodiscard]] std::span<const std::byte> as_bytes_of(const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  return std::as_bytes(std::span<const T>(v));
}
template <typename T>
[[nodiscard]] std::vector<T> records_of(std::span<const std::byte> bytes) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<T> out(bytes.size() / sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

// A string through bytes (messages of a failing rank).
[[nodiscard]] std::vector<std::byte> bytes_of(const std::string& s);
[[nodiscard]] std::string string_of(std::span<const std::byte> bytes);

}  // namespace macromd
