#pragma once
// Runs the real `macromd` binary of this build (one OpenMP thread unless told otherwise) and
// returns its exit status and everything it printed, stdout and stderr together.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "support/read_text.hpp"

namespace macromd::testing {

struct Result {
  int status = -1;     // the exit status; -1 if it did not exit normally
  std::string output;  // stdout and stderr together
};

// `command` run by the shell, its output captured.
inline Result run_shell(const std::string& command) {
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

inline Result run_macromd(const std::string& arguments, int threads = 1) {
  return run_shell("OMP_NUM_THREADS=" + std::to_string(threads) + " " + MACROMD_BINARY + " " +
                   arguments + " 2>&1");
}

// The same, with `directory` as the working directory (relative paths in `arguments` from it).
inline Result run_macromd_in(const std::string& directory, const std::string& arguments) {
  return run_shell("cd '" + directory + "' && OMP_NUM_THREADS=1 " + MACROMD_BINARY + " " +
                   arguments + " 2>&1");
}

}  // namespace macromd::testing
