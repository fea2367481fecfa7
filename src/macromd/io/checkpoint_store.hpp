#pragma once
// A folder of checkpoints (RUN_DIR/checkpoints/): each written atomically as
// `checkpoint-<step, 15 digits>.mdcp` (io/checkpoint_file.hpp), the oldest removed once more
// than `keep` are there (only after the new one is on disk, so at least one whole checkpoint
// exists at every moment after the first). Reading takes the newest that is valid and says
// which newer ones were rejected and why (a damaged or truncated file is skipped, not trusted).
#include <string>
#include <vector>

#include "macromd/io/checkpoint_file.hpp"

namespace macromd {

class CheckpointStore {
 public:
  // Throws std::invalid_argument when keep < 1.
  CheckpointStore(std::string folder, int keep);

  // Creates the folder if needed, writes the checkpoint and prunes; returns its path. Throws
  // RunError naming the file.
  std::string write(const Checkpoint& checkpoint);

  // The checkpoint files in the folder, newest (highest step) first.
  [[nodiscard]] std::vector<std::string> files() const;

  struct Found {
    Checkpoint checkpoint;
    std::string path;
    std::vector<std::string> rejected;  // the messages of newer files that could not be used
  };
  // Throws CheckpointError when there is none, or none is valid (with every file's reason).
  [[nodiscard]] Found newest_valid(const CheckpointExpectation& expected = {}) const;

  [[nodiscard]] static std::string file_name(std::int64_t step);

 private:
  std::string folder_;
  int keep_;
};

}  // namespace macromd
