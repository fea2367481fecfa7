#pragma once
// How a run's growing output files are opened: anew (a run from its start, which truncates
// them), or to continue them (`macromd resume`, after io/output_files.hpp has cut each back to
// the checkpoint and checked it). One switch for the process, set by the resume before any
// output is made, so that every writer opens its files alike without being told one by one.
#include <cstdio>
#include <string>

namespace macromd {

enum class OutputStart { kAnew, kContinue };

void set_output_start(OutputStart start);
[[nodiscard]] OutputStart output_start();

// Opens `path` for writing at its end (binary): truncated when anew, kept when continuing (and
// created if it does not exist yet). The stream's position is the file's end either way, so
// that a failed write can be cut back to it. nullptr and errno on failure.
[[nodiscard]] std::FILE* open_growing_file(const std::string& path);

}  // namespace macromd
