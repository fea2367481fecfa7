#include "macromd/app/view/binary_packet.hpp"

#include <bit>

namespace macromd::view {

static_assert(std::endian::native == std::endian::little, "the packet is little-endian");

std::string BinaryPacket::finish() const {
  const std::string header = header_.dump();
  std::string out(4, '\0');
  const auto length = static_cast<std::uint32_t>(header.size());
  for (int k = 0; k < 4; ++k) out[k] = static_cast<char>((length >> (8 * k)) & 0xff);
  out += header;
  while (out.size() % 8 != 0) out.push_back(' ');  // JSON allows trailing spaces
  out += data_;
  return out;
}

}  // namespace macromd::view
