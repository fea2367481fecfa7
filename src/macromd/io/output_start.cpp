#include "macromd/io/output_start.hpp"

#include <atomic>

namespace macromd {
namespace {

std::atomic<OutputStart> start_mode{OutputStart::kAnew};

}  // namespace

void set_output_start(OutputStart start) { start_mode.store(start); }

OutputStart output_start() { return start_mode.load(); }

std::FILE* open_growing_file(const std::string& path) {
  if (output_start() == OutputStart::kAnew) return std::fopen(path.c_str(), "wb");
  // "r+", not "a": in append mode ftell() reads 0 until the first write, and a failed first
  // write would then be cut back to an empty file.
  std::FILE* file = std::fopen(path.c_str(), "r+b");
  if (!file) return std::fopen(path.c_str(), "wb");
  if (std::fseek(file, 0, SEEK_END) != 0) {
    std::fclose(file);
    return nullptr;
  }
  return file;
}

}  // namespace macromd
