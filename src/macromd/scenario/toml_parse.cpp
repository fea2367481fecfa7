#include "macromd/scenario/toml_parse.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace macromd {
namespace {

// A position in the text that counts lines and columns the way toml++ does (columns in code
// points).
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  [[nodiscard]] bool done() const { return at_ >= text_.size(); }
  [[nodiscard]] unsigned char peek(std::size_t ahead = 0) const {
    return at_ + ahead < text_.size() ? static_cast<unsigned char>(text_[at_ + ahead]) : 0;
  }
  [[nodiscard]] bool at(std::string_view token) const {
    return text_.substr(at_).starts_with(token);
  }
  [[nodiscard]] const toml::source_position& position() const { return position_; }
  [[nodiscard]] std::string_view rest() const { return text_.substr(at_); }

  void advance(std::size_t bytes = 1) {
    for (; bytes > 0 && !done(); --bytes) {
      const auto c = static_cast<unsigned char>(text_[at_++]);
      if (c == '\n') {
        ++position_.line;
        position_.column = 1;
      } else if ((c & 0xC0) != 0x80) {  // a UTF-8 continuation byte does not start a column
        ++position_.column;
      }
    }
  }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  toml::source_position position_{1, 1};
};

// The code point that `text` starts with, if it starts with well-formed UTF-8.
std::optional<char32_t> leading_code_point(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const auto lead = static_cast<unsigned char>(text[0]);
  const int length = lead < 0x80                   ? 1
                     : lead >= 0xC2 && lead < 0xE0 ? 2
                     : lead >= 0xE0 && lead < 0xF0 ? 3
                     : lead >= 0xF0 && lead < 0xF5 ? 4
                                                   : 0;
  if (length == 0 || text.size() < static_cast<std::size_t>(length)) return std::nullopt;
  char32_t code = length == 1 ? lead : lead & (0x7F >> length);
  for (int k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[k]);
    if ((next & 0xC0) != 0x80) return std::nullopt;
    code = (code << 6) | (next & 0x3F);
  }
  return code;
}

std::string describe_character(std::string_view text) {
  const auto code = leading_code_point(text);
  if (!code) return fmt::format("the byte 0x{:02X}, which is not UTF-8", text[0] & 0xFF);
  const std::size_t length = *code < 0x800 ? 2 : *code < 0x10000 ? 3 : 4;
  return fmt::format("'{}' (U+{:04X})", text.substr(0, length), static_cast<std::uint32_t>(*code));
}

// The code points for which toml++ 3.3's whitespace table reaches __builtin_unreachable().
bool breaks_toml_whitespace_table(char32_t code) {
  return (code >= 0xA1 && code <= 0x499) || (code >= 0xFB16 && code <= 0xFEFE);
}

[[noreturn]] void fail(const Cursor& cursor, std::string_view source, const std::string& message) {
  throw toml::parse_error(message.c_str(), cursor.position(),
                          std::make_shared<const std::string>(source));
}

void skip_comment(Cursor& cursor) {
  while (!cursor.done() && cursor.peek() != '\n') cursor.advance();
}

// A one-line string after its opening quote: up to the closing quote, or to the line's end, where
// toml++ then reports it unterminated.
void skip_line_string(Cursor& cursor, char quote, bool escapes) {
  while (!cursor.done() && cursor.peek() != '\n') {
    const unsigned char c = cursor.peek();
    if (escapes && c == '\\') {
      cursor.advance(2);
    } else {
      cursor.advance();
      if (c == static_cast<unsigned char>(quote)) return;
    }
  }
}

// After a backslash: is it a line-ending backslash (only spaces and tabs up to the newline)?
bool is_line_ending_backslash(const Cursor& cursor) {
  for (std::size_t k = 1;; ++k) {
    const unsigned char c = cursor.peek(k);
    if (c == '\n') return true;
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
}

// A multi-line string after its opening delimiter, up to and with its closing one (which may have
// one or two quotes of content in front of it: `""""` ends a string whose last character is `"`).
void skip_multiline_string(Cursor& cursor, std::string_view delimiter, bool escapes,
                           std::string_view source) {
  const char quote = delimiter[0];
  while (!cursor.done()) {
    if (cursor.at(delimiter)) {
      cursor.advance(3);
      for (int extra = 0; extra < 2 && cursor.peek() == static_cast<unsigned char>(quote); ++extra)
        cursor.advance();
      return;
    }
    if (escapes && cursor.peek() == '\\' && is_line_ending_backslash(cursor)) {
      // toml++ trims the whitespace that follows and classifies the first character after it.
      cursor.advance();
      while (!cursor.done() && std::string_view(" \t\r\n").find(static_cast<char>(cursor.peek())) !=
                                   std::string_view::npos)
        cursor.advance();
      const auto code = leading_code_point(cursor.rest());
      if (code && breaks_toml_whitespace_table(*code)) {
        fail(cursor, source,
             fmt::format("{} right after a line-ending backslash in a multi-line string cannot be "
                         "read by this toml++ (3.3); write it as an escape, \\u{:04X}",
                         describe_character(cursor.rest()), static_cast<std::uint32_t>(*code)));
      }
    } else {
      cursor.advance(escapes && cursor.peek() == '\\' ? 2 : 1);
    }
  }
}

void reject_what_toml_cannot_read(std::string_view text, std::string_view source) {
  Cursor cursor(text);
  while (!cursor.done()) {
    if (cursor.peek() == '#') {
      skip_comment(cursor);
    } else if (cursor.at(R"(""")") || cursor.at("'''")) {
      const bool basic = cursor.peek() == '"';
      cursor.advance(3);
      skip_multiline_string(cursor, basic ? R"(""")" : "'''", basic, source);
    } else if (cursor.peek() == '"' || cursor.peek() == '\'') {
      const char quote = static_cast<char>(cursor.peek());
      cursor.advance();
      skip_line_string(cursor, quote, quote == '"');
    } else if (cursor.peek() >= 0x80) {
      fail(cursor, source,
           fmt::format("{} outside a string or comment: TOML allows characters that are not ASCII "
                       "only in quoted strings and comments",
                       describe_character(cursor.rest())));
    } else {
      cursor.advance();
    }
  }
}

}  // namespace

toml::table parse_toml(std::string_view text, std::string_view source) {
  reject_what_toml_cannot_read(text, source);
  return toml::parse(text, source);
}

}  // namespace macromd
