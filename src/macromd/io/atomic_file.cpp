#include "macromd/io/atomic_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "macromd/core/error.hpp"

namespace macromd {

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (!out) throw RunError(fmt::format("cannot write {}: {}", temporary, std::strerror(errno)));
  const bool written = std::fwrite(content.data(), 1, content.size(), out) == content.size();
  const int error = errno;
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw RunError(
        fmt::format("cannot write {}: {}", path, std::strerror(written ? errno : error)));
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw RunError(fmt::format("cannot rename {} to {}: {}", temporary, path, ec.message()));
  }
}

}  // namespace macromd
