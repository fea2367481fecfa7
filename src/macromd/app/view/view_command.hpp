#pragma once
// `macromd view` (view_command.cpp, docs/viewer.md).
#include <string>

namespace macromd {

struct ViewCommandOptions {
  std::string target;  // run directory or scenario file; empty: the current directory
  std::string host;    // empty: 127.0.0.1
  int port = 8050;     // 0: any free port
};

int view_command(const ViewCommandOptions& options);

}  // namespace macromd
