#include "macromd/app/view/view_frame.hpp"

#include "macromd/app/view/binary_packet.hpp"

namespace macromd::view {

std::string ViewFrame::packet() const {
  BinaryPacket p({{"step", step}, {"time", time}, {"n", n}});
  p.add("position", std::span<const float>(position));
  p.add("id", std::span<const std::uint32_t>(id));
  p.add("species", std::span<const std::uint16_t>(species));
  if (!body.empty()) p.add("body", std::span<const std::uint16_t>(body));
  for (const ViewColumn& c : columns) p.add("column:" + c.name, std::span<const float>(c.values));
  return p.finish();
}

}  // namespace macromd::view
