#include "macromd/core/error.hpp"

#include <fmt/format.h>

namespace macromd {

std::string InputError::formatted() const {
  std::string out;
  if (!where_.file.empty()) {
    out = where_.file;
    if (where_.line > 0) out += fmt::format(":{}", where_.line);
    if (where_.column > 0) out += fmt::format(":{}", where_.column);
    out += ": ";
  }
  out += what();
  if (!hint_.empty()) out += fmt::format(" ({})", hint_);
  return out;
}

}  // namespace macromd
