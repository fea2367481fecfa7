#pragma once
// The state of a step operation (thermostats, tools, walls, explosions, damage), as bytes: what
// a checkpoint stores so that a restarted run goes on exactly as the uninterrupted one would.
// Values are written in the machine's byte order, unaligned, with no padding; each operation
// writes and reads its own fields in the same order. A reader that runs out of bytes, or a
// tag that does not match, is a RunError naming what was being read: a checkpoint from another
// version or another scenario.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "macromd/core/error.hpp"

namespace macromd {

class StateWriter {
 public:
  // A scalar or a struct of scalars (anything trivially copyable).
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* bytes = reinterpret_cast<const char*>(&value);
    bytes_.append(bytes, sizeof(T));
  }
  template <typename T>
  void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
    put<std::uint64_t>(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put_string(std::string_view text) {
    put<std::uint64_t>(text.size());
    bytes_.append(text);
  }
  // A section mark: the reader checks it, so that a mismatch is found where it happens.
  void tag(std::string_view name) { put_string(name); }

  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}

  template <typename T>
  [[nodiscard]] T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <typename T>
  [[nodiscard]] std::vector<T> get_vector() {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("a list longer than the rest of the state");
    std::vector<T> values(n);
    if (n > 0) std::memcpy(values.data(), take(n * sizeof(T)), n * sizeof(T));
    return values;
  }
  [[nodiscard]] std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - at_) fail("a text longer than the rest of the state");
    return std::string(take(n), n);
  }
  // Reads a section mark and checks it is `name`.
  void expect(std::string_view name) {
    const std::string found = get_string();
    if (found != name) fail("section '" + std::string(name) + "', found '" + found + "'");
  }
  [[nodiscard]] bool at_end() const { return at_ == bytes_.size(); }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - at_) fail("more bytes than the state holds");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] static void fail(const std::string& what) {
    throw RunError("cannot read the saved state: expected " + what);
  }

  std::string_view bytes_;
  std::size_t at_ = 0;
};

}  // namespace macromd
