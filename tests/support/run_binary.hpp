#pragma once
// Runs the real `macromd` binary (one OpenMP thread) and returns its exit status and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace macromd::testing {

struct BinaryResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

inline BinaryResult run_macromd(const std::string& arguments) {
  const std::string command =
      std::string("OMP_NUM_THREADS=1 ") + MACROMD_BINARY + " " + arguments + " 2>&1";
  BinaryResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace macromd::testing
