#pragma once
// The growing files of a run directory at the moment of a checkpoint (every `*.part`: thermo,
// appended trajectories, probe series), so that a resumed run continues each exactly from there:
// path (relative to the run directory), length and xxHash64. On resume, each is cut back to its
// length and its bytes checked; what a killed run wrote after the checkpoint is dropped and
// written again. Every other output is written whole and atomically (frames, images, fields,
// collections rewritten at each frame): a resumed run writes again, byte for byte, those that
// came after the checkpoint. HDF5 files are changed in place by HDF5 and are not recorded here
// (their writer keeps a frame count in the checkpoint instead).
#include <cstdint>
#include <string>
#include <vector>

#include "macromd/core/state_stream.hpp"

namespace macromd {

struct OutputFileRecord {
  std::string path;  // relative to the run directory, '/'-separated
  std::uint64_t length = 0;
  std::uint64_t hash = 0;  // xxHash64 of the whole file
};

// Throws RunError naming a file that cannot be read.
[[nodiscard]] std::vector<OutputFileRecord> record_output_files(const std::string& run_dir);

void write_output_records(StateWriter& out, const std::vector<OutputFileRecord>& records);
[[nodiscard]] std::vector<OutputFileRecord> read_output_records(StateReader& in);

// Cuts every recorded file back to its length and checks its hash. A growing file that the run
// had completed (renamed from `.part`) after the checkpoint is named `.part` again first.
// Throws CheckpointError (exit 2) naming a file that is missing, shorter than at the checkpoint
// or different in its recorded bytes: the directory was changed since, and the run cannot
// continue it faithfully.
void restore_output_files(const std::string& run_dir, const std::vector<OutputFileRecord>& records);

}  // namespace macromd
