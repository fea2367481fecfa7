#include "macromd/parallel/communicator.hpp"

#include <algorithm>
#include <cassert>
#include <cstdlib>

#ifdef MACROMD_HAVE_MPI
#include <mpi.h>
#endif

namespace macromd {
namespace {

// Launchers that start ranks: OpenMPI's mpirun, PMIx (srun --mpi=pmix, OpenMPI 5), PMI-1/2
// (srun --mpi=pmi2, MPICH's hydra).
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

#ifdef MACROMD_HAVE_MPI
bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}
#endif

}  // namespace

bool mpi_built() {
#ifdef MACROMD_HAVE_MPI
  return true;
#else
  return false;
#endif
}

// The one instance world() hands out; MpiSession fills in its rank and size.
Communicator& Communicator::world_instance() {
  static Communicator instance;
  return instance;
}

MpiSession::MpiSession(int& argc, char**& argv) {
#ifdef MACROMD_HAVE_MPI
  if (!launched_by_mpi() || mpi_running()) return;
  MPI_Init(&argc, &argv);
  // Failures end the run with a message (every call is checked by MPI's default handler).
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
  started_ = true;
  Communicator& world = Communicator::world_instance();
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size_);
#else
  (void)argc;
  (void)argv;
  (void)launched_by_mpi;
#endif
}

MpiSession::~MpiSession() {
#ifdef MACROMD_HAVE_MPI
  if (started_ && mpi_running()) MPI_Finalize();
#endif
}

const Communicator& Communicator::world() { return world_instance(); }

bool Communicator::any(bool local) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1) {
    int in = local ? 1 : 0, out = 0;
    MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
    return out != 0;
  }
#endif
  return local;
}

std::int64_t Communicator::sum(std::int64_t local) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1) {
    std::int64_t out = 0;
    MPI_Allreduce(&local, &out, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
    return out;
  }
#endif
  return local;
}

void Communicator::sum_in_place(std::span<std::int64_t> values) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1 && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T,
                  MPI_SUM, MPI_COMM_WORLD);
#else
  (void)values;
#endif
}

void Communicator::max_in_place(std::span<std::int64_t> values) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1)
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T,
                  MPI_MAX, MPI_COMM_WORLD);
#else
  (void)values;
#endif
}

int Communicator::min(int local) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1) {
    int out = 0;
    MPI_Allreduce(&local, &out, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return out;
  }
#endif
  return local;
}

void Communicator::sum(std::span<double> values) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1 && !values.empty()) {
    const int n = static_cast<int>(values.size());
    std::vector<double> all(values.size() * static_cast<std::size_t>(size_));
    MPI_Allgather(values.data(), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, MPI_COMM_WORLD);
    for (std::size_t k = 0; k < values.size(); ++k) {
      double total = all[k];
      for (int r = 1; r < size_; ++r) total += all[static_cast<std::size_t>(r) * values.size() + k];
      values[k] = total;
    }
  }
#else
  (void)values;
#endif
}

void Communicator::exchange(std::span<const std::byte> out, int dest, std::vector<std::byte>& in,
                            int source) const {
  if (dest == rank_ && source == rank_) {
    in.assign(out.begin(), out.end());
    return;
  }
#ifdef MACROMD_HAVE_MPI
  std::uint64_t n_out = out.size(), n_in = 0;
  MPI_Sendrecv(&n_out, 1, MPI_UINT64_T, dest < 0 ? MPI_PROC_NULL : dest, 1, &n_in, 1, MPI_UINT64_T,
               source < 0 ? MPI_PROC_NULL : source, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  in.resize(source < 0 ? 0 : n_in);
  exchange_sized(out, dest, in, source);
#else
  assert(dest < 1 && source < 1);
  in.clear();
  if (source == 0) in.assign(out.begin(), out.end());
#endif
}

void Communicator::exchange_sized(std::span<const std::byte> out, int dest, std::span<std::byte> in,
                                  int source) const {
  if (dest == rank_ && source == rank_) {
    assert(in.size() == out.size());
    std::copy(out.begin(), out.end(), in.begin());
    return;
  }
#ifdef MACROMD_HAVE_MPI
  // Messages may exceed INT_MAX bytes at 1e8 particles per rank: they go as chunks of 1 GiB.
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  const std::size_t n_out = dest < 0 ? 0 : out.size(), n_in = source < 0 ? 0 : in.size();
  std::size_t sent = 0, received = 0;
  do {
    const std::size_t s = std::min(kChunk, n_out - sent), r = std::min(kChunk, n_in - received);
    MPI_Sendrecv(out.data() + sent, static_cast<int>(s), MPI_BYTE, dest < 0 ? MPI_PROC_NULL : dest,
                 2, in.data() + received, static_cast<int>(r), MPI_BYTE,
                 source < 0 ? MPI_PROC_NULL : source, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    sent += s;
    received += r;
  } while (sent < n_out || received < n_in);
#else
  assert(dest < 1 && source < 1);
  if (source == 0 && dest == 0) std::copy(out.begin(), out.end(), in.begin());
#endif
}

std::vector<std::vector<std::byte>> Communicator::gather(std::span<const std::byte> mine) const {
  std::vector<std::vector<std::byte>> all;
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1) {
    // Rank by rank (point to point): simple, with no int-sized displacements, and the order of
    // arrival does not matter because each rank's bytes land in their own slot.
    if (root()) {
      all.resize(size_);
      all[0].assign(mine.begin(), mine.end());
      for (int r = 1; r < size_; ++r) exchange({}, -1, all[r], r);
    } else {
      std::vector<std::byte> none;
      exchange(mine, 0, none, -1);
    }
    return all;
  }
#endif
  all.emplace_back(mine.begin(), mine.end());
  return all;
}

std::vector<std::vector<std::byte>> Communicator::all_gather(
    std::span<const std::byte> mine) const {
  std::vector<std::vector<std::byte>> all;
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1) {
    int n = static_cast<int>(mine.size());
    std::vector<int> sizes(size_), offsets(size_);
    MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = total;
      total += sizes[r];
    }
    std::vector<std::byte> flat(static_cast<std::size_t>(total));
    MPI_Allgatherv(mine.data(), n, MPI_BYTE, flat.data(), sizes.data(), offsets.data(), MPI_BYTE,
                   MPI_COMM_WORLD);
    all.resize(size_);
    for (int r = 0; r < size_; ++r)
      all[r].assign(flat.begin() + offsets[r], flat.begin() + offsets[r] + sizes[r]);
    return all;
  }
#endif
  all.emplace_back(mine.begin(), mine.end());
  return all;
}

void Communicator::broadcast(std::vector<std::byte>& bytes, int from) const {
#ifdef MACROMD_HAVE_MPI
  if (size_ > 1) {
    std::uint64_t n = bytes.size();
    MPI_Bcast(&n, 1, MPI_UINT64_T, from, MPI_COMM_WORLD);
    bytes.resize(n);
    if (n > 0) MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_BYTE, from, MPI_COMM_WORLD);
  }
#else
  (void)bytes;
  (void)from;
#endif
}

void Communicator::abort(int code) const {
#ifdef MACROMD_HAVE_MPI
  if (mpi_running()) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

std::vector<std::byte> bytes_of(const std::string& s) {
  std::vector<std::byte> out(s.size());
  std::memcpy(out.data(), s.data(), s.size());
  return out;
}

std::string string_of(std::span<const std::byte> bytes) {
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

}  // namespace macromd
