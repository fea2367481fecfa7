// libFuzzer target: the checkpoint reader. Anything but a checkpoint encode_checkpoint wrote
// must be refused with a CheckpointError; what it accepts must encode back to the same bytes.
#include <cstdint>
#include <string_view>

#include "macromd/io/checkpoint_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const macromd::Checkpoint c = macromd::decode_checkpoint(bytes, "fuzz.mdcp");
    if (macromd::encode_checkpoint(c) != bytes) __builtin_trap();
  } catch (const macromd::CheckpointError&) {
  }
  return 0;
}
