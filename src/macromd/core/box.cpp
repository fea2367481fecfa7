#include "macromd/core/box.hpp"

#include <fmt/format.h>

#include <cmath>

#include "macromd/core/error.hpp"

namespace macromd {

std::string_view to_string(Boundary b) {
  switch (b) {
    case Boundary::kPeriodic:
      return "periodic";
    case Boundary::kReflecting:
      return "reflecting";
    case Boundary::kOpen:
      return "open";
  }
  return "?";
}

template <int D>
void validate(const Box<D>& box) {
  for (int d = 0; d < D; ++d) {
    if (!std::isfinite(box.lo[d]) || !std::isfinite(box.hi[d]) || !(box.lo[d] < box.hi[d]))
      throw InputError(
          fmt::format("box extent along {} is [{}, {}]: it must be finite with lo < hi",
                      kAxisName[d], box.lo[d], box.hi[d]));
  }
}

template void validate<2>(const Box<2>&);
template void validate<3>(const Box<3>&);

}  // namespace macromd
