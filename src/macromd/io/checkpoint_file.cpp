#include "macromd/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <xxhash.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace macromd {
namespace {

constexpr std::string_view kMagic = "MMDCKPT\n";
constexpr std::size_t kHeaderSize = 44;  // through the section count
constexpr std::size_t kChecksumSize = 8;
constexpr std::size_t kMaxNameLength = 255;

template <typename T>
void put(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out += static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xff);
}

// Reads fixed-size little-endian fields from a byte range, failing with what was being read.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  template <typename T>
  T get(std::string_view what) {
    need(sizeof(T), what);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    at_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string_view take(std::uint64_t n, std::string_view what) {
    need(n, what);
    const std::string_view s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  [[nodiscard]] std::size_t at() const { return at_; }

 private:
  void need(std::uint64_t n, std::string_view what) const {
    if (n > bytes_.size() - at_)
      throw CheckpointError(
          fmt::format("checkpoint {}: {} at byte {} runs past the end of the "
                      "content ({} bytes): the file is malformed",
                      source_, what, at_, bytes_.size()));
  }
  std::string_view bytes_;
  const std::string& source_;
  std::size_t at_ = 0;
};

[[noreturn]] void fail_io(const std::string& what, const std::string& path, int error) {
  throw RunError(fmt::format("cannot {} {}: {}", what, path, std::strerror(error)));
}

}  // namespace

std::uint64_t checksum64(std::string_view bytes) { return XXH64(bytes.data(), bytes.size(), 0); }

const std::string* Checkpoint::find(std::string_view name) const {
  for (const CheckpointSection& s : sections)
    if (s.name == name) return &s.bytes;
  return nullptr;
}

std::string encode_checkpoint(const Checkpoint& c) {
  if (c.dimension != 2 && c.dimension != 3)
    throw std::invalid_argument(fmt::format("checkpoint dimension {}", c.dimension));
  std::set<std::string_view> names;
  std::uint64_t length = kHeaderSize + kChecksumSize;
  for (const CheckpointSection& s : c.sections) {
    if (s.name.empty() || s.name.size() > kMaxNameLength || !names.insert(s.name).second)
      throw std::invalid_argument(fmt::format("checkpoint section name '{}'", s.name));
    length += 4 + s.name.size() + 8 + s.bytes.size();
  }
  std::string out;
  out.reserve(length);
  out += kMagic;
  put<std::uint32_t>(out, kCheckpointVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.dimension));
  put<std::uint64_t>(out, c.scenario_hash);
  put<std::int64_t>(out, c.step);
  put<std::uint64_t>(out, length);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(c.sections.size()));
  for (const CheckpointSection& s : c.sections) {
    put<std::uint32_t>(out, static_cast<std::uint32_t>(s.name.size()));
    out += s.name;
    put<std::uint64_t>(out, s.bytes.size());
    out += s.bytes;
  }
  put<std::uint64_t>(out, checksum64(out));
  return out;
}

Checkpoint decode_checkpoint(std::string_view bytes, const std::string& source,
                             const CheckpointExpectation& expected) {
  // In the order that makes each message true: what the file is, which format, whether it is
  // whole, whether it is intact, and only then what it holds.
  if (bytes.size() < kHeaderSize && kMagic.starts_with(bytes.substr(0, kMagic.size())))
    throw CheckpointError(
        fmt::format("checkpoint {} is truncated: {} bytes, shorter than its "
                    "header ({} bytes)",
                    source, bytes.size(), kHeaderSize));
  if (bytes.size() < kMagic.size() || bytes.substr(0, kMagic.size()) != kMagic)
    throw CheckpointError(fmt::format(
        "{} is not a macromd checkpoint (it does not start with the magic bytes)", source));
  Reader header(bytes, source);
  (void)header.take(kMagic.size(), "the magic");
  const auto version = header.get<std::uint32_t>("the format version");
  if (version != kCheckpointVersion)
    throw CheckpointError(
        fmt::format("checkpoint {} has format version {}; this macromd reads "
                    "version {}",
                    source, version, kCheckpointVersion));
  const auto dimension = header.get<std::uint32_t>("the dimension");
  const auto scenario_hash = header.get<std::uint64_t>("the scenario hash");
  const auto step = header.get<std::int64_t>("the step");
  const auto length = header.get<std::uint64_t>("the file length");
  if (bytes.size() < length)
    throw CheckpointError(fmt::format("checkpoint {} is truncated: {} of its {} bytes", source,
                                      bytes.size(), length));
  if (bytes.size() > length)
    throw CheckpointError(fmt::format("checkpoint {} has {} bytes after its end (at byte {})",
                                      source, bytes.size() - length, length));
  if (length < kHeaderSize + kChecksumSize)
    throw CheckpointError(
        fmt::format("checkpoint {} states a length of {} bytes, shorter than "
                    "its header",
                    source, length));
  const std::string_view content = bytes.substr(0, length - kChecksumSize);
  Reader tail(bytes.substr(length - kChecksumSize), source);
  const auto stored = tail.get<std::uint64_t>("the checksum");
  const std::uint64_t computed = checksum64(content);
  if (stored != computed)
    throw CheckpointError(
        fmt::format("checkpoint {} is damaged: its xxHash64 is {:016x}, the "
                    "content's is {:016x}",
                    source, stored, computed));
  if (dimension != 2 && dimension != 3)
    throw CheckpointError(fmt::format("checkpoint {} has dimension {}", source, dimension));

  Checkpoint c;
  c.dimension = static_cast<int>(dimension);
  c.scenario_hash = scenario_hash;
  c.step = step;
  Reader r(content, source);
  (void)r.take(kHeaderSize - 4, "the header");
  const auto count = r.get<std::uint32_t>("the section count");
  std::set<std::string, std::less<>> names;
  for (std::uint32_t k = 0; k < count; ++k) {
    const auto name_length = r.get<std::uint32_t>(fmt::format("the name length of section {}", k));
    if (name_length == 0 || name_length > kMaxNameLength)
      throw CheckpointError(
          fmt::format("checkpoint {}: section {} has a name of {} bytes", source, k, name_length));
    CheckpointSection s;
    s.name = std::string(r.take(name_length, fmt::format("the name of section {}", k)));
    if (!names.insert(s.name).second)
      throw CheckpointError(
          fmt::format("checkpoint {}: section '{}' appears twice", source, s.name));
    const auto size = r.get<std::uint64_t>(fmt::format("the length of section '{}'", s.name));
    s.bytes = std::string(r.take(size, fmt::format("section '{}'", s.name)));
    c.sections.push_back(std::move(s));
  }
  if (r.at() != content.size())
    throw CheckpointError(fmt::format("checkpoint {}: {} bytes after its last section", source,
                                      content.size() - r.at()));

  if (expected.dimension && *expected.dimension != c.dimension)
    throw CheckpointError(fmt::format("checkpoint {} is of a {}D run; the scenario is {}D", source,
                                      c.dimension, *expected.dimension));
  if (expected.scenario_hash && *expected.scenario_hash != c.scenario_hash)
    throw CheckpointError(
        fmt::format("checkpoint {} was written for another scenario (hash "
                    "{:016x}; this one's is {:016x})",
                    source, c.scenario_hash, *expected.scenario_hash));
  return c;
}

void write_checkpoint_file(const std::string& path, const Checkpoint& checkpoint) {
  const std::string bytes = encode_checkpoint(checkpoint);
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io("create", temporary, errno);
  const auto discard = [&](const char* what, int error) {
    ::close(fd);
    ::unlink(temporary.c_str());
    fail_io(what, temporary, error);
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) discard("write", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) discard("fsync", errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail_io("close", temporary, error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw RunError(
        fmt::format("cannot rename {} to {}: {}", temporary, path, std::strerror(error)));
  }
  // The rename is durable only once the folder's entry is on disk.
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) fail_io("open the folder", folder, errno);
  const bool synced = ::fsync(dir) == 0;
  const int error = errno;
  ::close(dir);
  if (!synced) fail_io("fsync the folder", folder, error);
}

Checkpoint read_checkpoint_file(const std::string& path, const CheckpointExpectation& expected) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CheckpointError(fmt::format("cannot read checkpoint {}: {}", path, std::strerror(errno)));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw CheckpointError(fmt::format("cannot read checkpoint {}", path));
  return decode_checkpoint(bytes, path, expected);
}

}  // namespace macromd
