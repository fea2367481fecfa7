// libFuzzer target: the LAMMPS data reader. Malformed files must end in an InputError naming
// file:line; anything else escaping is a bug.
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/lammps_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = macromd::fuzz::write_input(data, size, ".data");
  try {
    (void)macromd::read_lammps_data(path);
  } catch (const macromd::InputError&) {
  }
  return 0;
}
