#pragma once
// The readers under test take a path: each input is written to a file of this process's own
// under /dev/shm (memory; the temporary directory when there is none) and read from there.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace macromd::fuzz {

inline const std::string& input_path(const char* extension) {
  static const std::string path = [extension] {
    const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm")
                                          ? "/dev/shm"
                                          : std::filesystem::temp_directory_path();
    return (dir / ("macromd_fuzz_" + std::to_string(getpid()) + extension)).string();
  }();
  return path;
}

inline const std::string& write_input(const std::uint8_t* data, std::size_t size,
                                      const char* extension) {
  const std::string& path = input_path(extension);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  return path;
}

}  // namespace macromd::fuzz
