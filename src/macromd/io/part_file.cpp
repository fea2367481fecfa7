#include "macromd/io/part_file.hpp"

#include <fmt/format.h>
#include <stdio_ext.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "macromd/core/error.hpp"
#include "macromd/io/output_start.hpp"

namespace macromd {

PartFile::PartFile(std::string path) : path_(std::move(path)) {
  file_ = open_growing_file(part_path());
  if (!file_)
    throw RunError(fmt::format("cannot create {}: {}", part_path(), std::strerror(errno)));
}

PartFile::~PartFile() {
  if (file_) std::fclose(file_);
}

void PartFile::fail(std::string_view what, std::string_view reason) {
  failed_ = true;
  throw RunError(fmt::format("cannot {} {} (kept as {}): {}", what, path_, part_path(), reason));
}

void PartFile::check_usable() const {
  if (failed_)
    throw RunError(
        fmt::format("cannot write {}: an earlier write to {} failed", path_, part_path()));
  if (!file_) throw RunError(fmt::format("cannot write {}: it is already complete", path_));
}

void PartFile::cut_back(long whole) {
  // The frame that failed may be half on disk: drop it, and what stdio still holds of it, so
  // that the file ends with its last whole frame. Shrinking needs no space, so it works on a
  // full disk and under a file-size limit.
  __fpurge(file_);
  if (whole >= 0) (void)!ftruncate(fileno(file_), whole);
}

void PartFile::append(std::string_view text) {
  check_usable();
  const long whole = std::ftell(file_);
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0) {
    const int error = errno;
    cut_back(whole);
    fail("write", std::strerror(error));
  }
}

void PartFile::append_with(const std::function<void(std::FILE*)>& write) {
  check_usable();
  const long whole = std::ftell(file_);
  try {
    write(file_);
  } catch (const RunError& e) {
    cut_back(whole);
    fail("write", e.what());
  }
}

void PartFile::complete() {
  if (failed_ || !file_) return;
  const bool flushed = std::fflush(file_) == 0;
  const int error = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) fail("complete", std::strerror(flushed ? errno : error));
  std::error_code ec;
  std::filesystem::rename(part_path(), path_, ec);
  if (ec) fail("rename to", ec.message());
}

}  // namespace macromd
