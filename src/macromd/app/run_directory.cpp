#include "macromd/app/run_directory.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "macromd/core/error.hpp"

namespace macromd {

void create_run_directory(const std::string& path, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!force)
      throw InputError(fmt::format("run directory '{}' already exists", path), {},
                       "choose another with --out, or replace it with --force");
    fs::remove_all(path, ec);
    if (ec) throw RunError(fmt::format("cannot remove '{}': {}", path, ec.message()));
  }
  fs::create_directories(path, ec);
  if (ec) throw RunError(fmt::format("cannot create run directory '{}': {}", path, ec.message()));
}

}  // namespace macromd
