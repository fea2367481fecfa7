#pragma once
// Writing TOML literals so that they read back exactly: doubles in their shortest round-trip
// form and always as floats (`1.0`, not `1`), strings quoted and escaped.
#include <string>
#include <string_view>
#include <vector>

namespace macromd {

[[nodiscard]] std::string toml_float(double value);
[[nodiscard]] std::string toml_string(std::string_view value);
[[nodiscard]] std::string toml_floats(const std::vector<double>& values);
[[nodiscard]] std::string toml_strings(const std::vector<std::string>& values);

}  // namespace macromd
