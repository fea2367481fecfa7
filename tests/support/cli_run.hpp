#pragma once
// Runs the real `macromd` binary, for end-to-end tests of the command line.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace macromd::testing {

struct CliResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// `macromd <arguments>` run by the shell in `directory` (empty: the current one), one thread.
inline CliResult run_macromd(const std::string& arguments, const std::string& directory = "") {
  std::string command =
      "OMP_NUM_THREADS=1 " + std::string(MACROMD_BINARY) + " " + arguments + " 2>&1";
  if (!directory.empty()) command = "cd '" + directory + "' && " + command;
  CliResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace macromd::testing
