#pragma once
// One field of a CSV line as RFC 4180 writes it: as it is, unless it holds a comma, a double
// quote or a line break; then in double quotes, with each double quote doubled. Names from a
// scenario (bodies, walls) may hold commas and quotes; line breaks and NUL the parser refuses.
#include <string>
#include <string_view>

namespace macromd {

[[nodiscard]] inline std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

}  // namespace macromd
