// parse_toml: the guard in front of toml++ 3.3 rejects what that version cannot classify safely
// (non-ASCII outside strings and comments) and leaves everything else to toml::parse.
#include "macromd/scenario/toml_parse.hpp"

#include <gtest/gtest.h>

#include <string>

namespace macromd {
namespace {

// The parse_error parse_toml throws for `text`, or an empty description if it accepted it.
toml::parse_error rejection(const std::string& text) {
  try {
    (void)parse_toml(text, "t.toml");
  } catch (const toml::parse_error& error) {
    return error;
  }
  return toml::parse_error("", toml::source_position{0, 0});
}

TEST(ParseToml, NonAsciiInStringsAndCommentsIsTextAsBefore) {
  const std::string text =
      "# Größe, Σ, ﬀ, \xef\xbb\xbe\n"
      "a = \"é after \\\" an escaped quote ü\"  # and a comment: ж\n"
      "b = 'literal ü'\n"
      "c = \"\"\"multi\nline é\"\"\"\"\n"
      "d = '''multi ''ü'' literal''''\n"
      "e = \"\"\"continued \\\n    plain\"\"\"\n"
      "f = \"\"\"continued \\   \n\n   \xe2\x80\x80 a space that toml++ can classify\"\"\"\n"
      "g = 1\n";
  const toml::table guarded = parse_toml(text, "t.toml");
  EXPECT_EQ(guarded, toml::parse(text));
  EXPECT_EQ(guarded["a"].value_or(std::string()), "é after \" an escaped quote ü");
  EXPECT_EQ(guarded["c"].value_or(std::string()), "multi\nline é\"");
  EXPECT_EQ(guarded["d"].value_or(std::string()), "multi ''ü'' literal'");
  EXPECT_EQ(guarded["e"].value_or(std::string()), "continued plain");
  EXPECT_EQ(guarded["g"].value_or(0), 1);
}

TEST(ParseToml, NonAsciiAfterAValueIsRejectedWhereItIs) {
  const toml::parse_error error = rejection("a = 1\nsteps = 10\xce\x9c\n");
  EXPECT_EQ(error.source().begin.line, 2u);
  EXPECT_EQ(error.source().begin.column, 11u);
  EXPECT_NE(
      std::string(error.description()).find("'\xce\x9c' (U+039C) outside a string or comment"),
      std::string::npos)
      << error.description();
}

TEST(ParseToml, ColumnsCountCodePointsNotBytes) {
  // "é" inside the string is two bytes but one column, as toml++ counts.
  const toml::parse_error error = rejection("a = \"é\" ü\n");
  EXPECT_EQ(error.source().begin.line, 1u);
  EXPECT_EQ(error.source().begin.column, 9u);
}

TEST(ParseToml, TheUpperBrokenRangeIsRejectedToo) {
  // U+FEFE, in the last block of toml++'s whitespace table, after a line-ending backslash.
  const toml::parse_error error = rejection("a = \"\"\"x \\\n  \xef\xbb\xbe\"\"\"\n");
  EXPECT_EQ(error.source().begin.line, 2u);
  EXPECT_EQ(error.source().begin.column, 3u);
  EXPECT_NE(std::string(error.description()).find("U+FEFE"), std::string::npos);
}

TEST(ParseToml, AnUnterminatedStringIsLeftToToml) {
  // The guard stops a one-line string at the line's end, so the next line is code again.
  const toml::parse_error error = rejection("a = \"open\nb = ü\n");
  EXPECT_EQ(error.source().begin.line, 2u);
  EXPECT_EQ(error.source().begin.column, 5u);
  EXPECT_THROW((void)parse_toml("a = \"open\n"), toml::parse_error);
}

TEST(ParseToml, ValidDocumentsParseAsWithToml) {
  const std::string text = "[x]\ny = [1, 2, {z = \"#not a comment\"}]\nw = 'a\"b'\n";
  EXPECT_EQ(parse_toml(text), toml::parse(text));
}

}  // namespace
}  // namespace macromd
