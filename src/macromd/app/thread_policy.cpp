#include "macromd/app/thread_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace macromd {

void apply_thread_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;  // the user's
  if (::setenv("OMP_WAIT_POLICY", "PASSIVE", 0) != 0) return;
  // The same program, arguments and (now) environment; on failure, run on with spinning threads.
  ::execv("/proc/self/exe", argv);
}

}  // namespace macromd
