// The scenario schema (scenario/schema.cpp) against the docs: every key of every section is in
// the key table its section names (docs/scenario.md, docs/rendering.md, docs/fields.md) and
// those tables list no other key. Also what the parser and --set take from the schema.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "macromd/force/wall_kinds.hpp"
#include "macromd/render/colormap.hpp"
#include "macromd/scenario/parse.hpp"
#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/toml_reader.hpp"
#include "support/run_macromd.hpp"

namespace macromd {
namespace {

using testing::read_text;

// The names in the first column of every table whose header starts with `| key |`, between the
// heading that starts with `heading` and the next heading. A row may name several keys
// (`every`, `samples`, ...). Empty (and a failure) when there is no such heading.
std::set<std::string> documented_keys(const std::string& markdown, const std::string& heading) {
  std::set<std::string> keys;
  std::istringstream in(markdown);
  std::string line;
  bool inside = false, found = false, key_table = false, in_table = false;
  const std::regex name("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.starts_with("#")) {
      inside = line.starts_with(heading);
      found = found || inside;
      in_table = false;
      continue;
    }
    if (!inside) continue;
    if (!line.starts_with("|")) {
      in_table = false;
      continue;
    }
    if (!in_table) {  // the header row
      in_table = true;
      key_table = line.starts_with("| key |");
      continue;
    }
    if (!key_table || line.starts_with("|---")) continue;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::sregex_iterator it(first.begin(), first.end(), name), end; it != end; ++it)
      keys.insert((*it)[1]);
  }
  EXPECT_TRUE(found) << "no heading starting with " << heading;
  return keys;
}

TEST(DocumentedKeys, ReadsKeyTablesUnderTheirHeadingOnly) {
  const std::string doc =
      "# Top\n| key | type |\n|---|---|\n| `outside` | x |\n"
      "## `[box]` (required)\ntext\n\n| key | type |\n|---|---|\n| `lo` | vector |\n"
      "| `hi`, `boundary` | x |\n\n| kind | formula |\n|---|---|\n| `lj93` | y |\n"
      "## `[next]`\n| key | type |\n|---|---|\n| `other` | x |\n";
  EXPECT_EQ(documented_keys(doc, "## `[box]`"), (std::set<std::string>{"lo", "hi", "boundary"}));
}

TEST(Schema, DocsListEveryKeyAndNoOther) {
  // Per documented place (file and heading), the keys the schema says are there.
  std::map<std::pair<std::string, std::string>, std::set<std::string>> expected;
  for (const SectionSpec& section : scenario_schema()) {
    if (section.docs.empty()) {
      EXPECT_FALSE(section.same_keys_as.empty())
          << section.path << " has no documentation place and shares no documented keys";
    }
    for (const DocPlace& place : section.docs) {
      auto& keys = expected[{place.file, place.heading}];
      for (const KeySpec& key : schema_key_specs(section.path))
        keys.insert(place.prefix + key.name);
    }
  }
  for (const auto& [place, keys] : expected) {
    const std::string doc = read_text(std::string(MACROMD_SOURCE_DIR) + "/" + place.first);
    const std::set<std::string> documented = documented_keys(doc, place.second);
    for (const std::string& key : keys)
      EXPECT_TRUE(documented.contains(key))
          << place.first << " under '" << place.second << "' does not document " << key
          << " (declared in scenario/schema.cpp)";
    for (const std::string& key : documented)
      EXPECT_TRUE(keys.contains(key)) << place.first << " under '" << place.second << "' documents "
                                      << key << ", which scenario/schema.cpp does not declare";
  }
}

TEST(Schema, EveryKeyHasTypeDefaultMeaningAndReader) {
  for (const SectionSpec& section : scenario_schema()) {
    EXPECT_FALSE(section.consumer.empty()) << section.path;
    if (!section.same_keys_as.empty()) continue;
    EXPECT_FALSE(section.keys.empty()) << section.path;
    std::set<std::string> seen;
    for (const KeySpec& key : section.keys) {
      const std::string path = section.path + "." + key.name;
      EXPECT_TRUE(seen.insert(key.name).second) << path << " is declared twice";
      EXPECT_FALSE(key.type.empty()) << path;
      EXPECT_FALSE(key.fallback.empty()) << path;
      EXPECT_FALSE(key.doc.empty()) << path;
    }
  }
}

TEST(Schema, TopSectionsAndArraysOfTables) {
  EXPECT_EQ(
      schema_top_sections(),
      (std::vector<std::string>{"simulation", "stage", "box", "species", "pair", "body", "gravity",
                                "drag", "wall", "explosion", "output", "units", "sweep"}));
  for (const char* path :
       {"stage", "species", "pair", "body", "gravity", "drag", "wall", "explosion",
        "output.trajectory", "output.image", "output.field", "output.profile", "output.probe"})
    EXPECT_TRUE(schema_is_table_array(path)) << path;
  for (const char* path : {"simulation", "output", "body.shape", "body.shape.parts", "nosuch"})
    EXPECT_FALSE(schema_is_table_array(path)) << path;
  ASSERT_NE(schema_array_named("probe"), nullptr);
  EXPECT_EQ(schema_array_named("probe")->plural, "probes");
  EXPECT_EQ(schema_array_named("parts")->singular, "part");
  EXPECT_EQ(schema_array_named("nosuch"), nullptr);
}

TEST(Schema, ParserRefusesWhatTheSchemaLacksAndTakesWhatItHas) {
  const std::string base =
      "[simulation]\ndimension = 2\n[[stage]]\nsteps = 10\n[box]\nhi = [10, 10]\n"
      "[[species]]\nname = \"a\"\n[[body]]\nspecies = \"a\"\n"
      "shape = { type = \"rectangle\", lo = [1, 1], hi = [5, 5] }\n"
      "lattice = { type = \"square\", spacing = 1.0 }\n";
  // Every declared choice of the image colouring is accepted...
  for (const std::string& q : schema_choices("output.image", "color_by")) {
    EXPECT_NO_THROW((void)parse_scenario(
        base + "[[output.image]]\nevery = 5\ncolor_by = \"" + q + "\"\n", "s.toml", ""))
        << q;
  }
  // ... and a name the schema does not list is not.
  try {
    (void)parse_scenario(base + "[[output.image]]\nevery = 5\ncolor_by = \"temperature\"\n",
                         "s.toml", "");
    ADD_FAILURE() << "an undeclared colour quantity was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown colour quantity 'temperature'"),
              std::string::npos)
        << e.what();
  }
  // Every declared [simulation] key is known to the parser.
  EXPECT_NO_THROW((void)parse_scenario(base + "\n", "s.toml", ""));
  for (const std::string& key : schema_keys("simulation")) {
    if (key == "dimension") continue;
    try {
      (void)parse_scenario(base, "s.toml", "", {{"simulation." + key, "1"}});
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
    }
  }
}

TEST(Schema, DescribesKeysWithTypeDefaultAndReader) {
  const std::string text = describe_schema("simulation.timestep");
  EXPECT_NE(text.find("simulation.timestep  (number > 0; default 0.005)"), std::string::npos)
      << text;
  EXPECT_NE(text.find("integration step, tau"), std::string::npos) << text;
  EXPECT_NE(text.find("read by setup/build_model"), std::string::npos) << text;
  EXPECT_EQ(describe_schema("simulation.timestep").find("skin"), std::string::npos);
  EXPECT_NE(
      describe_schema("output.probe").find("output.probe.radius  (number > 0; default required)"),
      std::string::npos);
  EXPECT_TRUE(describe_schema("nosuch").empty());
}

// The section of key `key` inside `parent` (a shared-keys section's sub-sections are those of
// the section it shares with: a region's parts are a shape's), or null.
const SectionSpec* child_section(const SectionSpec& parent, const std::string& key) {
  for (const std::string& base : {parent.path, parent.same_keys_as}) {
    if (base.empty()) continue;
    for (const SectionSpec& s : scenario_schema())
      if (s.path == base + "." + key) return &s;
  }
  return nullptr;
}

// Every key of `table` is declared in `section`, and every sub-table in its sub-section.
void expect_declared(const toml::table& table, const SectionSpec& section, const std::string& at) {
  const auto& keys = schema_key_specs(section.path);
  for (const auto& [k, node] : table) {
    const std::string key(k.str());
    const std::string path = at + "." + key;
    if (std::none_of(keys.begin(), keys.end(), [&](const KeySpec& d) { return d.name == key; })) {
      ADD_FAILURE() << "scenario.resolved.toml writes " << path << ", which " << section.path
                    << " does not declare";
      continue;
    }
    const SectionSpec* child = child_section(section, key);
    if (child == nullptr) continue;  // a value (species_map is a table of names)
    if (const auto* sub = node.as_table()) expect_declared(*sub, *child, path);
    if (const auto* array = node.as_array())
      for (const toml::node& element : *array)
        if (const auto* sub = element.as_table()) expect_declared(*sub, *child, path + "[]");
  }
}

// scenario.resolved.toml writes only keys the schema declares.
TEST(Schema, ResolvedScenarioWritesOnlyDeclaredKeys) {
  for (const char* file : {"complete.toml", "complete3d.toml", "physics_keys.toml"}) {
    SCOPED_TRACE(file);
    const std::string text =
        to_resolved_toml(load_scenario(std::string(MACROMD_TEST_DATA) + "/" + file));
    const toml::table document = toml::parse(text);
    for (const auto& [k, node] : document) {
      const std::string key(k.str());
      const auto top = schema_top_sections();
      ASSERT_NE(std::find(top.begin(), top.end(), key), top.end()) << key;
      if (const auto* table = node.as_table()) expect_declared(*table, schema_section(key), key);
      if (const auto* array = node.as_array())
        for (const toml::node& element : *array)
          expect_declared(*element.as_table(), schema_section(key), key + "[]");
    }
  }
}

// The value a default of the schema stands for, when it is a TOML value ("0.005", "[800, 600]",
// "\"png\""); null for words ("mixed", "all zeros", "**required**").
std::optional<toml::table> literal_default(const std::string& fallback) {
  try {
    return toml::parse("v = " + fallback);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

std::string text_of(const toml::node& node) {
  std::ostringstream out;
  node.visit([&out](const auto& v) {
    if constexpr (toml::is_number<decltype(v)>)
      out << static_cast<double>(v.get());  // 2 and 2.0 are the same default
    else
      out << v;
  });
  return out.str();
}

// Every key of `resolved` that `source` did not write holds the schema's default, where the
// schema gives it as a value; returns how many were compared.
int expect_defaults(const toml::table& resolved, const toml::table* source,
                    const SectionSpec& section, const std::string& at) {
  int compared = 0;
  for (const KeySpec& key : schema_key_specs(section.path)) {
    const toml::node* value = resolved.get(key.name);
    if (value == nullptr) continue;
    const toml::node* written = source ? source->get(key.name) : nullptr;
    if (const SectionSpec* child = child_section(section, key.name)) {
      if (const auto* sub = value->as_table())
        compared += expect_defaults(*sub, written ? written->as_table() : nullptr, *child,
                                    at + "." + key.name);
      if (const auto* array = value->as_array()) {
        const toml::array* from = written ? written->as_array() : nullptr;
        for (std::size_t i = 0; i < array->size(); ++i)
          if (const auto* sub = (*array)[i].as_table())
            compared +=
                expect_defaults(*sub, from && i < from->size() ? (*from)[i].as_table() : nullptr,
                                *child, fmt::format("{}.{}[{}]", at, key.name, i));
      }
      continue;
    }
    if (written != nullptr) continue;
    const auto fallback = literal_default(key.fallback);
    if (!fallback) continue;
    const toml::node& expected = *fallback->get("v");
    // A default for every axis ("periodic") is written out per axis.
    const toml::array* per_axis = expected.is_array() ? nullptr : value->as_array();
    for (std::size_t i = 0; i < (per_axis ? per_axis->size() : 1); ++i)
      EXPECT_EQ(text_of(per_axis ? (*per_axis)[i] : *value), text_of(expected))
          << at << "." << key.name << ": the parser's default is not the schema's " << key.fallback;
    ++compared;
  }
  return compared;
}

// What the parser fills in for an absent key is the default the schema (and so the docs and
// `macromd keys`) gives.
TEST(Schema, DefaultsAreWhatTheParserFillsIn) {
  int compared = 0;
  for (const char* file :
       {"minimal.toml", "complete.toml", "complete3d.toml", "physics_keys.toml"}) {
    SCOPED_TRACE(file);
    const std::string path = std::string(MACROMD_TEST_DATA) + "/" + file;
    const toml::table source = toml::parse_file(path);
    const toml::table resolved = toml::parse(to_resolved_toml(load_scenario(path)));
    for (const std::string& top : schema_top_sections()) {
      const toml::node* value = resolved.get(top);
      if (value == nullptr) continue;
      const toml::node* written = source.get(top);
      if (const auto* table = value->as_table())
        compared += expect_defaults(*table, written ? written->as_table() : nullptr,
                                    schema_section(top), top);
      if (const auto* array = value->as_array()) {
        const toml::array* from = written ? written->as_array() : nullptr;
        for (std::size_t i = 0; i < array->size(); ++i)
          compared += expect_defaults(*(*array)[i].as_table(),
                                      from && i < from->size() ? (*from)[i].as_table() : nullptr,
                                      schema_section(top), fmt::format("{}[{}]", top, i));
      }
    }
  }
  EXPECT_GT(compared, 20);  // the test looked at something
}

// The colormaps the parser allows are the renderer's (render/colormap.cpp has the maps).
TEST(Schema, ColormapsAreTheRenderersOwn) {
  const auto& names = Colormap::names();
  EXPECT_EQ(schema_choices("output.image", "colormap"),
            std::vector<std::string>(names.begin(), names.end()));
}

TEST(KeysCommand, ListsKeysOfAPrefixAndRefusesAnUnknownOne) {
  const auto listed = testing::run_macromd("keys output.trajectory");
  EXPECT_EQ(listed.status, 0) << listed.output;
  EXPECT_NE(listed.output.find("output.trajectory.compression  (integer 0 ... 9; default 0)"),
            std::string::npos)
      << listed.output;
  EXPECT_NE(listed.output.find("read by io/trajectory_factory"), std::string::npos);
  EXPECT_EQ(listed.output.find("output.image"), std::string::npos);
  const auto unknown = testing::run_macromd("keys outptu");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no scenario key starts with 'outptu' (did you mean 'output'?)"),
            std::string::npos)
      << unknown.output;
}

// The table of wall kinds in docs/scenario.md (the rows after "| kind | energy | use |") lists
// each kind of force/wall_kinds.hpp once, with the registry's formula, and no other kind.
TEST(Schema, WallKindsTableIsTheRegistry) {
  const std::string doc = read_text(std::string(MACROMD_SOURCE_DIR) + "/docs/scenario.md");
  std::istringstream in(doc);
  std::string line;
  while (std::getline(in, line) && line.rfind("| kind | energy | use |", 0) != 0) {
  }
  ASSERT_TRUE(in) << "docs/scenario.md has no '| kind | energy | use |' table";
  std::getline(in, line);  // |---|---|---|
  std::map<std::string, std::string> documented;
  const std::regex row(R"(^\| `([a-z0-9]+)` \| ([^|]*) \|)");
  std::smatch m;
  while (std::getline(in, line) && std::regex_search(line, m, row))
    EXPECT_TRUE(documented.emplace(m[1], m[2]).second) << m[1] << " is documented twice";
  for (const WallKindSpec& kind : wall_kinds()) {
    const auto it = documented.find(std::string(kind.name));
    ASSERT_NE(it, documented.end()) << "docs/scenario.md's wall kinds lack " << kind.name;
    EXPECT_EQ(it->second, kind.energy) << kind.name;
  }
  EXPECT_EQ(documented.size(), wall_kinds().size()) << "docs/scenario.md lists a kind the "
                                                       "registry (force/wall_kinds.hpp) lacks";
  EXPECT_EQ(schema_choices("wall", "kind"), wall_kind_names());
}

}  // namespace
}  // namespace macromd
