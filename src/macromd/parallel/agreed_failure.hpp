#pragma once
// A failure that every rank of a distributed run learns of at the same point of the run, so that
// they can end together: rank 0 then writes the manifest (`failed` or `unstable`) and the last
// good state gathered from every rank, and every rank returns the serial exit status instead of
// being killed by MPI_Abort (docs/engine.md, "Distributed runs").
//
// An agreement point is a collective that every rank reaches alike: each rank runs some local
// work (a finite check, a write on rank 0) and catches what it throws; then the ranks learn
// whether any failed, and if so all throw the lowest failing rank's error. The work must not
// itself wait for other ranks, or a rank that fails before its collective leaves the others
// waiting in it.
#include <exception>
#include <string>

#include "macromd/core/error.hpp"
#include "macromd/parallel/communicator.hpp"

namespace macromd {

class AgreedFailure : public RunError {
 public:
  AgreedFailure(std::string message, bool unstable, int rank)
      : RunError(std::move(message)), unstable(unstable), rank(rank) {}
  bool unstable;  // an InstabilityError (exit 3), else a failed run (exit 1)
  int rank;       // the rank that failed first
};

// Collective. `failure` is what this rank's work threw (null: nothing). When some rank has one,
// every rank throws the same AgreedFailure: the message of the lowest failing rank (prefixed by
// "on rank R of N: " when that is not rank 0).
void agree_on_failure(const Communicator& comm, std::exception_ptr failure);

// Collective: runs `work` here and agrees on its failure on any rank.
template <typename Work>
void run_agreed(const Communicator& comm, Work&& work) {
  std::exception_ptr failure;
  try {
    work();
  } catch (...) {
    failure = std::current_exception();
  }
  agree_on_failure(comm, failure);
}

}  // namespace macromd
