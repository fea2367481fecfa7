#pragma once
// The binary answers of the viewer's API (frames, field windows, previews): typed arrays that the
// browser maps without parsing numbers.
//
//   uint32 (little-endian)  length L of the header
//   L bytes                 header, JSON: {... caller's keys ..., "arrays": [{"name", "type",
//                           "offset", "count"}]}; type is f32, u32 or u16, offset counts bytes
//                           from the start of the data block
//   padding                 to a multiple of 8 bytes from the start of the packet
//   data                    the arrays back to back, each starting at a multiple of 8 bytes
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

namespace macromd::view {

class BinaryPacket {
 public:
  explicit BinaryPacket(nlohmann::json header) : header_(std::move(header)) {
    header_["arrays"] = nlohmann::json::array();
  }
  void add(const std::string& name, std::span<const float> values) { add_raw(name, "f32", values); }
  void add(const std::string& name, std::span<const std::uint32_t> values) {
    add_raw(name, "u32", values);
  }
  void add(const std::string& name, std::span<const std::uint16_t> values) {
    add_raw(name, "u16", values);
  }
  // The whole packet.
  [[nodiscard]] std::string finish() const;

 private:
  template <typename T>
  void add_raw(const std::string& name, const char* type, std::span<const T> values) {
    while (data_.size() % 8 != 0) data_.push_back('\0');
    header_["arrays"].push_back(
        {{"name", name}, {"type", type}, {"offset", data_.size()}, {"count", values.size()}});
    data_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
  }

  nlohmann::json header_;
  std::string data_;
};

}  // namespace macromd::view
