#include "macromd/scenario/overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/suggest.hpp"
#include "macromd/scenario/toml_parse.hpp"
#include "macromd/scenario/toml_text.hpp"

namespace macromd {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    segments.emplace_back(trim(path.substr(start, dot - start)));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return segments;
}

bool is_index(std::string_view s) {
  return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

// A word that TOML would reject unquoted but a shell user means as a string: `open`, `run-2`,
// `data/start.data`.
bool is_bare_word(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("._-+/:").find(c) != std::string_view::npos;
  });
}

// How the elements of the arrays of tables are called in messages.
struct Kind {
  std::string singular, plural;
  bool default_names;  // unnamed elements are called "<singular><n>"
};

// From the schema's arrays of tables (scenario/schema.cpp): "probe" -> probe, probes.
Kind kind_of(const std::string& key) {
  if (const SectionSpec* section = schema_array_named(key))
    return {section->singular, section->plural, section->default_names};
  return {"element", "elements", false};
}

// The arrays of tables a scenario has; a path through one that does not exist yet names an
// element that is not there.
bool is_table_array_path(const std::string& path) { return schema_is_table_array(path); }

std::string element_name(const toml::node& element, const Kind& kind, std::size_t index) {
  if (const auto* table = element.as_table()) {
    if (const auto* name = table->get_as<std::string>("name")) return name->get();
    if (kind.default_names) return fmt::format("{}{}", kind.singular, index + 1);
  }
  return {};
}

// The index of the element of `array` that `segment` names, by name or index.
std::size_t element(const toml::array& array, const std::string& segment, const std::string& key,
                    const std::string& source) {
  const Kind kind = kind_of(key);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < array.size(); ++i) {
    std::string name = element_name(array[i], kind, i);
    if (name == segment) return i;
    if (!name.empty()) names.push_back(std::move(name));
  }
  if (is_index(segment)) {
    const std::size_t index = std::stoul(segment);
    if (index < array.size()) return index;
    throw InputError(fmt::format("index {} is out of range: there {} {} {}", index,
                                 array.size() == 1 ? "is" : "are", array.size(),
                                 array.size() == 1 ? kind.singular : kind.plural),
                     {source});
  }
  std::string hint;
  if (!names.empty()) {
    hint = suggestion_hint(segment, names, "");
    hint += fmt::format("{}{}: {}", hint.empty() ? "" : " ", kind.plural, join(names));
  } else if (array.empty()) {
    hint = fmt::format("there are no {}", kind.plural);
  } else {
    hint = fmt::format("address them by index, 0 to {}", array.size() - 1);
  }
  throw InputError(fmt::format("no {} named '{}'", kind.singular, segment), {source},
                   std::move(hint));
}

// `value` as TOML assigned to the dotted `keys`, parsed with `source` as its file name so that
// errors in it point at the --set argument.
toml::table parse_assignment(const std::vector<std::string>& keys, const std::string& value,
                             const std::string& source) {
  std::string lhs;
  for (const auto& key : keys) {
    if (!lhs.empty()) lhs += '.';
    lhs += toml_string(key);
  }
  try {
    return parse_toml(lhs + " = " + value, source);
  } catch (const toml::parse_error& error) {
    if (is_bare_word(value)) return parse_toml(lhs + " = " + toml_string(value), source);
    throw InputError(fmt::format("'{}' is not a TOML value: {}", value, error.description()),
                     {source}, "strings with spaces or brackets need quotes: --set 'key=\"a b\"'");
  }
}

}  // namespace

Override parse_override(std::string_view argument) {
  const std::size_t equals = argument.find('=');
  const SourcePosition where{override_source(argument)};
  if (equals == std::string_view::npos) {
    throw InputError("expected key.path=value", where,
                     "for example --set body.tool.velocity=[0,-0.5]");
  }
  Override result{std::string(trim(argument.substr(0, equals))),
                  std::string(trim(argument.substr(equals + 1)))};
  if (result.path.empty()) throw InputError("no key path before '='", where);
  for (const auto& segment : split_path(result.path)) {
    if (segment.empty())
      throw InputError(fmt::format("empty segment in the key path '{}'", result.path), where);
  }
  if (result.value.empty())
    throw InputError("no value after '='", where, "strings may be quoted: --set key='\"\"'");
  if (result.value.find_first_of("\n\r") != std::string::npos) {
    throw InputError("the value must be one line", where);
  }
  return result;
}

void apply_override(toml::table& document, const Override& override) {
  const std::string source = override_source(override.path);
  const std::vector<std::string> segments = split_path(override.path);
  for (const auto& segment : segments) {
    if (segment.empty()) throw InputError("empty segment in the key path", {source});
  }

  // Walk down to the container of the last segment, or to the first table that lacks the next.
  toml::node* current = &document;
  std::string walked;    // path so far, for messages
  std::string last_key;  // the table key of the array we are in, for its element kind
  std::size_t next = 0;
  for (; next + 1 < segments.size(); ++next) {
    const std::string& segment = segments[next];
    const std::string here = walked.empty() ? segment : walked + "." + segment;
    if (auto* table = current->as_table()) {
      toml::node* child = table->get(segment);
      if (child == nullptr) {
        // The rest of the path is created, unless it goes through an element of an array of
        // tables that is not there ("output.trajectory.0.every" without any trajectory).
        std::string created = walked;
        for (std::size_t j = next; j + 1 < segments.size(); ++j) {
          if (!created.empty()) created += '.';
          created += segments[j];
          if (is_table_array_path(created)) {
            const Kind kind = kind_of(segments[j]);
            throw InputError(fmt::format("no {} named '{}'", kind.singular, segments[j + 1]),
                             {source}, fmt::format("there are no {}", kind.plural));
          }
        }
        break;
      }
      current = child;
      last_key = segment;
    } else if (auto* array = current->as_array()) {
      current = &(*array)[element(*array, segment, last_key, source)];
    } else {
      throw InputError(
          fmt::format("'{}' is {}, which has no '{}'", walked, describe(*current), segment),
          {source});
    }
    walked = here;
  }

  const std::vector<std::string> rest(segments.begin() + static_cast<std::ptrdiff_t>(next),
                                      segments.end());
  if (auto* table = current->as_table()) {
    toml::table assignment = parse_assignment(rest, override.value, source);
    for (auto&& [key, value] : assignment) {
      value.visit(
          [&, &key = key](auto& v) { table->insert_or_assign(toml::key(key), std::move(v)); });
    }
    return;
  }
  if (auto* array = current->as_array()) {
    const std::size_t index = element(*array, rest.front(), last_key, source);
    if ((*array)[index].is_table()) {
      const Kind kind = kind_of(last_key);
      throw InputError(fmt::format("names a whole {}; set one of its keys", kind.singular),
                       {source}, fmt::format("for example --set {}.name=...", override.path));
    }
    toml::table assignment = parse_assignment({"v"}, override.value, source);
    assignment["v"].node()->visit([&](auto& v) {
      array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(index), std::move(v));
    });
    return;
  }
  throw InputError(
      fmt::format("'{}' is {}, which has no '{}'", walked, describe(*current), rest.front()),
      {source});
}

}  // namespace macromd
