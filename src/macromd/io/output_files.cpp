#include "macromd/io/output_files.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "macromd/core/error.hpp"
#include "macromd/io/checkpoint_file.hpp"

namespace macromd {
namespace {

namespace fs = std::filesystem;

// Growing files only: every other output is written whole, atomically, and a resumed run
// writes again whatever came after the checkpoint.
bool recorded(const fs::path& relative) {
  if (relative.begin()->string() == "checkpoints") return false;
  return relative.extension() == ".part" && relative.stem().extension() != ".h5";
}

// xxHash64 of the first `length` bytes of `path`, read in blocks; nullopt-like -1 on error.
bool hash_prefix(const std::string& path, std::uint64_t length, std::uint64_t& hash) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  XXH64_state_t* state = XXH64_createState();
  XXH64_reset(state, 0);
  std::vector<char> block(1 << 20);
  std::uint64_t done = 0;
  bool ok = true;
  while (done < length) {
    const ssize_t n =
        ::read(fd, block.data(), std::min<std::uint64_t>(block.size(), length - done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    XXH64_update(state, block.data(), static_cast<std::size_t>(n));
    done += static_cast<std::uint64_t>(n);
  }
  ::close(fd);
  hash = XXH64_digest(state);
  XXH64_freeState(state);
  return ok;
}

}  // namespace

std::vector<OutputFileRecord> record_output_files(const std::string& run_dir) {
  std::vector<OutputFileRecord> records;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(run_dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const fs::path relative = fs::relative(it->path(), run_dir, ec);
    if (ec || !recorded(relative)) continue;
    OutputFileRecord r;
    r.path = relative.generic_string();
    r.length = it->file_size(ec);
    if (ec || !hash_prefix(it->path().string(), r.length, r.hash))
      throw RunError(fmt::format("cannot read {} for the checkpoint: {}", it->path().string(),
                                 ec ? ec.message() : std::strerror(errno)));
    records.push_back(std::move(r));
  }
  if (ec) throw RunError(fmt::format("cannot list {}: {}", run_dir, ec.message()));
  std::sort(records.begin(), records.end(),
            [](const OutputFileRecord& a, const OutputFileRecord& b) { return a.path < b.path; });
  return records;
}

void write_output_records(StateWriter& out, const std::vector<OutputFileRecord>& records) {
  out.tag("output files");
  out.put<std::uint64_t>(records.size());
  for (const OutputFileRecord& r : records) {
    out.put_string(r.path);
    out.put(r.length);
    out.put(r.hash);
  }
}

std::vector<OutputFileRecord> read_output_records(StateReader& in) {
  in.expect("output files");
  const auto count = in.get<std::uint64_t>();
  std::vector<OutputFileRecord> records;
  for (std::uint64_t k = 0; k < count; ++k) {
    OutputFileRecord r;
    r.path = in.get_string();
    r.length = in.get<std::uint64_t>();
    r.hash = in.get<std::uint64_t>();
    records.push_back(std::move(r));
  }
  return records;
}

void restore_output_files(const std::string& run_dir,
                          const std::vector<OutputFileRecord>& records) {
  for (const OutputFileRecord& r : records) {
    const fs::path path = fs::path(run_dir) / r.path;
    std::error_code ec;
    if (path.extension() == ".part" && !fs::exists(path, ec)) {
      // The run completed this file after the checkpoint: it grows on from the checkpoint again.
      const fs::path completed = fs::path(path).replace_extension();
      if (fs::exists(completed, ec)) fs::rename(completed, path, ec);
    }
    if (!fs::exists(path, ec))
      throw CheckpointError(fmt::format(
          "cannot resume: {} was written before the checkpoint and is gone", path.string()));
    const std::uint64_t length = fs::file_size(path, ec);
    if (ec || length < r.length)
      throw CheckpointError(
          fmt::format("cannot resume: {} is shorter ({} bytes) than at the checkpoint ({} bytes)",
                      path.string(), ec ? 0 : length, r.length));
    if (length > r.length && ::truncate(path.c_str(), static_cast<off_t>(r.length)) != 0)
      throw RunError(fmt::format("cannot cut {} back to the checkpoint: {}", path.string(),
                                 std::strerror(errno)));
    std::uint64_t hash = 0;
    if (!hash_prefix(path.string(), r.length, hash))
      throw RunError(fmt::format("cannot read {}: {}", path.string(), std::strerror(errno)));
    if (hash != r.hash)
      throw CheckpointError(
          fmt::format("cannot resume: {} differs from what the run had written at the checkpoint",
                      path.string()));
  }
}

}  // namespace macromd
