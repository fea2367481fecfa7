#pragma once
// The scenario schema: every section and key of a scenario file, declared once
// (scenario/schema.cpp) with its type, range, default, one line of documentation and who reads
// it. The parser takes its lists of allowed keys and of allowed names (boundaries, formats,
// colour quantities, ...) from here, `--set` takes its arrays of tables, `macromd check --keys`
// prints it, and tests/scenario/schema_docs_test.cpp checks that docs/scenario.md,
// docs/rendering.md and docs/fields.md document every key and no other.
//
// Adding a key: one `key(...)` line in its section in schema.cpp, the reading code in
// scenario/parse.cpp (or, for a key passed on to its writer, nothing: mark it passed_on()), and
// its row in the docs table the section names.
#include <string>
#include <string_view>
#include <vector>

namespace macromd {

struct KeySpec {
  std::string name;
  std::string type;      // as docs/scenario.md says it: "number", "vector", "array of strings"
  std::string range;     // "> 0", ">= 0", "0 ... 9"; empty: any value of the type
  std::string fallback;  // the default as the docs give it; "**required**" when there is none
  std::string doc;       // what it means, one line
  std::vector<std::string> choices = {};  // the allowed strings, when the value is a name
  // Kept by the parser as TOML text (OutputSpec::options) for its consumer to check.
  bool passed_on = false;
  std::string consumer = {};  // who reads it, when not the section's consumer

  KeySpec one_of(std::vector<std::string> names) && {
    choices = std::move(names);
    return std::move(*this);
  }
  KeySpec passed_on_to(std::string reader) && {
    passed_on = true;
    consumer = std::move(reader);
    return std::move(*this);
  }
};

// Where a section's keys are documented: the table(s) under the heading of `file` that starts
// with `heading`, whose key column names them with `prefix` ("thermostat.type").
struct DocPlace {
  std::string file;
  std::string heading;
  std::string prefix = {};
};

struct SectionSpec {
  std::string path;      // dotted, without element names: "simulation", "output.trajectory"
  std::string singular;  // how messages call an element of an array of tables
  std::string plural;
  bool array = false;          // an array of tables ([[stage]])
  bool default_names = false;  // its unnamed elements are called "<singular><n>"
  std::string consumer;        // who reads its values
  std::vector<DocPlace> docs;
  std::vector<KeySpec> keys;
  std::string same_keys_as = {};  // a section whose keys it shares (a shape is a shape)
};

// Every section, in the order of docs/scenario.md; the top-level ones also in the order the
// parser allows them.
[[nodiscard]] const std::vector<SectionSpec>& scenario_schema();
// The section at `path` (asserts that there is one).
[[nodiscard]] const SectionSpec& schema_section(std::string_view path);
// The keys of `path` (its shared ones for a same_keys_as section), in declaration order.
[[nodiscard]] const std::vector<KeySpec>& schema_key_specs(std::string_view path);
// Their names; the passed-on ones only, or the others only.
[[nodiscard]] std::vector<std::string> schema_keys(std::string_view path);
[[nodiscard]] std::vector<std::string> schema_parsed_keys(std::string_view path);
[[nodiscard]] std::vector<std::string> schema_passed_on_keys(std::string_view path);
// The names `key` of section `path` allows (asserts that it has a list).
[[nodiscard]] const std::vector<std::string>& schema_choices(std::string_view path,
                                                             std::string_view key);
// The top-level sections ([simulation], [[stage]], ...).
[[nodiscard]] std::vector<std::string> schema_top_sections();
// The array of tables whose path ends in `key` ("trajectory" -> output.trajectory), or null.
[[nodiscard]] const SectionSpec* schema_array_named(std::string_view key);
// Whether `path` ("output.probe") is an array of tables at a fixed place in the document.
[[nodiscard]] bool schema_is_table_array(std::string_view path);

// The schema as text for `macromd check --keys [PREFIX]`: every key whose dotted path starts
// with `prefix`, with its type, range, default and meaning.
[[nodiscard]] std::string describe_schema(std::string_view prefix);

}  // namespace macromd
