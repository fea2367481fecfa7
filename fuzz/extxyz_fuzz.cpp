// libFuzzer target: the extended XYZ reader, and the writer on whatever it accepted (what it
// reads it must be able to write again, or refuse with std::invalid_argument).
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "fuzz_input_file.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/extxyz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = macromd::fuzz::write_input(data, size, ".extxyz");
  try {
    const std::vector<macromd::XyzFrame> frames = macromd::read_extxyz(path);
    std::FILE* sink = std::fopen("/dev/null", "wb");
    for (const macromd::XyzFrame& f : frames) {
      try {
        macromd::write_extxyz_frame(sink, f);
      } catch (const std::invalid_argument&) {
      }
    }
    std::fclose(sink);
  } catch (const macromd::InputError&) {
  }
  return 0;
}
