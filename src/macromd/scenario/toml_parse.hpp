#pragma once
// The one way macromd parses TOML text: toml::parse behind a guard against a toml++ 3.3 defect.
//
// toml++ 3.3.0 (Debian 12) classifies a code point after a value, or after a line-ending backslash
// in a multi-line basic string, with `is_non_ascii_horizontal_whitespace`, whose lookup table
// reaches `__builtin_unreachable()` for U+00A1..U+0499 and U+FB16..U+FEFE (marzer/tomlplusplus
// issues #190 and #295, fixed upstream after 3.3). `steps = 10é` is undefined behaviour there,
// found by our libFuzzer smoke run. TOML allows non-ASCII text only in strings and comments, so
// such a character anywhere else is an error either way: the guard reports it, with its line and
// column, before toml++ sees the text. Inside strings and comments nothing changes.
#include <toml++/toml.h>

#include <string_view>

namespace macromd {

// toml::parse(text, source), or the toml::parse_error that a non-ASCII character outside strings
// and comments (or right after a line-ending backslash in a multi-line basic string) deserves.
[[nodiscard]] toml::table parse_toml(std::string_view text, std::string_view source = {});

}  // namespace macromd
