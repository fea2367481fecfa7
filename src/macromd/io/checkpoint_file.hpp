#pragma once
// The checkpoint container: a versioned binary file of named sections of bytes, with the
// dimension, the scenario's hash and the step it was taken at, checked by an xxHash64 of the
// whole content. It knows nothing of what the sections hold (the step operations write their
// own state into them); it guarantees that what is read back is exactly what was written, for
// this scenario and this format, or says precisely why not.
//
// Layout (all integers little-endian):
//   offset  size  field
//   0       8     magic "MMDCKPT\n"
//   8       4     format version (kCheckpointVersion)
//   12      4     dimension (2 or 3)
//   16      8     scenario hash (the caller's, e.g. xxHash64 of scenario.resolved.toml)
//   24      8     step
//   32      8     length of the whole file in bytes, checksum included
//   40      4     number of sections
//   44      ...   per section: name length (4), name (UTF-8, 1..255 bytes), payload length (8),
//                 payload
//   end-8   8     xxHash64 (seed 0) of every byte before it
//
// Written atomically (write_checkpoint_file): to `path.tmp`, fsync, rename over `path`, fsync of
// the folder, so that after a crash at any moment `path` is either the old file or the new one,
// whole, and on disk.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "macromd/core/error.hpp"

namespace macromd {

inline constexpr std::uint32_t kCheckpointVersion = 1;

// A checkpoint that cannot be used: not one of ours, damaged, truncated, of another format
// version, dimension or scenario. Bad input (exit 2): the message names the file and says why.
class CheckpointError : public InputError {
 public:
  explicit CheckpointError(std::string message) : InputError(std::move(message)) {}
};

struct CheckpointSection {
  std::string name;
  std::string bytes;
};

struct Checkpoint {
  int dimension = 2;
  std::uint64_t scenario_hash = 0;
  std::int64_t step = 0;
  std::vector<CheckpointSection> sections;

  // The payload of the section called `name`, or nullptr.
  [[nodiscard]] const std::string* find(std::string_view name) const;
};

// What the reader must find; unset fields are not checked.
struct CheckpointExpectation {
  std::optional<int> dimension;
  std::optional<std::uint64_t> scenario_hash;
};

// The file's bytes. Throws std::invalid_argument for a section name that is empty, longer than
// 255 bytes or repeated, or a dimension other than 2 or 3.
[[nodiscard]] std::string encode_checkpoint(const Checkpoint& checkpoint);
// Throws CheckpointError (naming `source`) for anything but the bytes encode_checkpoint wrote,
// or when they do not meet `expected`.
[[nodiscard]] Checkpoint decode_checkpoint(std::string_view bytes, const std::string& source,
                                           const CheckpointExpectation& expected = {});

// Atomic and durable as described above. Throws RunError naming the file on any failure (and
// removes the temporary file).
void write_checkpoint_file(const std::string& path, const Checkpoint& checkpoint);
// Throws CheckpointError as decode_checkpoint, and when the file cannot be read.
[[nodiscard]] Checkpoint read_checkpoint_file(const std::string& path,
                                              const CheckpointExpectation& expected = {});

// xxHash64 (seed 0) of `bytes`: the checksum above, and a scenario hash for callers.
[[nodiscard]] std::uint64_t checksum64(std::string_view bytes);

}  // namespace macromd
