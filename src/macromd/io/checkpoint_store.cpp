#include "macromd/io/checkpoint_store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace macromd {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPrefix = "checkpoint-";
constexpr std::string_view kSuffix = ".mdcp";

bool is_checkpoint_name(const std::string& name) {
  if (name.size() != kPrefix.size() + 15 + kSuffix.size()) return false;
  if (!name.starts_with(kPrefix) || !name.ends_with(kSuffix)) return false;
  return std::all_of(name.begin() + kPrefix.size(), name.end() - kSuffix.size(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

CheckpointStore::CheckpointStore(std::string folder, int keep)
    : folder_(std::move(folder)), keep_(keep) {
  if (keep < 1) throw std::invalid_argument("a checkpoint store keeps at least one");
}

std::string CheckpointStore::file_name(std::int64_t step) {
  return fmt::format("{}{:015d}{}", kPrefix, step, kSuffix);
}

std::string CheckpointStore::write(const Checkpoint& checkpoint) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec)
    throw RunError(
        fmt::format("cannot create the checkpoint folder {}: {}", folder_, ec.message()));
  const std::string path = (fs::path(folder_) / file_name(checkpoint.step)).string();
  write_checkpoint_file(path, checkpoint);
  const std::vector<std::string> all = files();
  for (std::size_t k = static_cast<std::size_t>(keep_); k < all.size(); ++k) {
    if (all[k] == path) continue;
    fs::remove(all[k], ec);  // a file that stays is only an extra old checkpoint
  }
  return path;
}

std::vector<std::string> CheckpointStore::files() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_checkpoint_name(it->path().filename().string()))
      out.push_back(it->path().string());
  // Fixed-width step numbers: name order is step order.
  std::sort(out.begin(), out.end(), std::greater<>());
  return out;
}

CheckpointStore::Found CheckpointStore::newest_valid(const CheckpointExpectation& expected) const {
  Found found;
  for (const std::string& path : files()) {
    try {
      found.checkpoint = read_checkpoint_file(path, expected);
      found.path = path;
      return found;
    } catch (const CheckpointError& e) {
      found.rejected.push_back(e.what());
    }
  }
  if (found.rejected.empty()) throw CheckpointError(fmt::format("no checkpoint in {}", folder_));
  std::string reasons;
  for (const std::string& r : found.rejected) reasons += "\n  " + r;
  throw CheckpointError(fmt::format("no usable checkpoint in {}:{}", folder_, reasons));
}

}  // namespace macromd
