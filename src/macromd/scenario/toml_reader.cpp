#include "macromd/scenario/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "macromd/scenario/suggest.hpp"

namespace macromd {

namespace {

constexpr std::string_view kOverridePrefix = "--set ";

bool written_before(const toml::source_region& a, const toml::source_region& b) {
  return std::pair(a.begin.line, a.begin.column) < std::pair(b.begin.line, b.begin.column);
}

bool from_override(const toml::source_region& region) {
  return region.path && region.path->starts_with(kOverridePrefix);
}

}  // namespace

std::string override_source(std::string_view path) {
  return fmt::format("{}{}", kOverridePrefix, path);
}

SourcePosition position_of(const toml::source_region& region) {
  SourcePosition where;
  if (region.path) where.file = *region.path;
  if (!from_override(region)) {
    where.line = static_cast<int>(region.begin.line);
    where.column = static_cast<int>(region.begin.column);
  }
  return where;
}

std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return fmt::format("{}", node.as_integer()->get());
    case toml::node_type::floating_point:
      return fmt::format("{}", node.as_floating_point()->get());
    case toml::node_type::boolean:
      return node.as_boolean()->get() ? "true" : "false";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

void fail_at(const toml::node& node, std::string_view path, std::string_view message,
             std::string hint) {
  throw InputError(fmt::format("{}: {}", path, message), position_of(node.source()),
                   std::move(hint));
}

double number_of(const toml::node& node, std::string_view path) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get()))
      fail_at(node, path, fmt::format("must be finite, got {}", f->get()));
    return f->get();
  }
  const bool quoted_number = node.is_string() && !node.as_string()->get().empty() &&
                             std::isdigit(static_cast<unsigned char>(node.as_string()->get()[0]));
  fail_at(node, path, fmt::format("expected a number, got {}", describe(node)),
          quoted_number ? "write numbers without quotes" : "");
}

std::int64_t integer_of(const toml::node& node, std::string_view path) {
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* f = node.as_floating_point()) {
    const double v = f->get();
    fail_at(node, path, fmt::format("expected an integer, got {}", v),
            std::isfinite(v) && v == std::floor(v) ? fmt::format("write {:.0f}", v) : "");
  }
  fail_at(node, path, fmt::format("expected an integer, got {}", describe(node)));
}

std::string string_of(const toml::node& node, std::string_view path) {
  if (const auto* s = node.as_string()) return s->get();
  fail_at(node, path, fmt::format("expected a string, got {}", describe(node)));
}

std::vector<double> vector_of(const toml::node& node, std::string_view path, std::size_t size) {
  const auto* array = node.as_array();
  if (array == nullptr) {
    fail_at(node, path,
            fmt::format("expected an array of {} numbers, got {}", size, describe(node)));
  }
  if (array->size() != size) {
    fail_at(node, path,
            fmt::format("expected an array of {} numbers, got {} value{}", size, array->size(),
                        array->size() == 1 ? "" : "s"));
  }
  std::vector<double> out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    out.push_back(number_of((*array)[i], fmt::format("{}[{}]", path, i)));
  }
  return out;
}

TableReader::TableReader(const toml::table& table, std::string path, std::string title)
    : table_(&table), path_(std::move(path)), title_(std::move(title)) {}

void TableReader::rename(std::string path) {
  path_ = std::move(path);
  title_ = path_;
}

void TableReader::allow_only(std::span<const std::string> allowed) const {
  const toml::key* unknown = nullptr;
  for (const auto& [key, value] : *table_) {
    if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
    if (unknown == nullptr || written_before(key.source(), unknown->source())) unknown = &key;
  }
  if (unknown == nullptr) return;
  const std::string name(unknown->str());
  const std::string message = path_.empty() ? fmt::format("unknown section '{}'", name)
                                            : fmt::format("unknown key '{}' in {}", name, title_);
  const auto* value = table_->get(name);
  const SourcePosition where = from_override(value->source()) ? position_of(value->source())
                                                              : position_of(unknown->source());
  throw InputError(message, where,
                   suggestion_hint(name, allowed, path_.empty() ? "sections" : "known keys"));
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

const toml::node* TableReader::find(std::string_view key) const { return table_->get(key); }

std::vector<std::string> TableReader::keys() const {
  std::vector<const toml::key*> keys;
  for (const auto& [key, value] : *table_) keys.push_back(&key);
  std::stable_sort(keys.begin(), keys.end(), [](const toml::key* a, const toml::key* b) {
    return written_before(a->source(), b->source());
  });
  std::vector<std::string> out;
  for (const auto* key : keys) out.emplace_back(key->str());
  return out;
}

SourcePosition TableReader::table_position() const { return position_of(table_->source()); }

SourcePosition TableReader::key_position(std::string_view key) const {
  const auto it = table_->find(key);
  if (it == table_->end()) return table_position();
  // A key that a `--set` replaced is reported at the `--set` argument, not at the file's line.
  if (from_override(it->second.source())) return position_of(it->second.source());
  return position_of(it->first.source());
}

Origin TableReader::origin() const {
  Origin origin;
  origin.table = table_position();
  for (const auto& [key, value] : *table_) {
    origin.keys.emplace(std::string(key.str()), key_position(key.str()));
  }
  return origin;
}

void TableReader::fail(std::string_view key, std::string_view message, std::string hint) const {
  const auto* node = find(key);
  const SourcePosition where = node != nullptr ? position_of(node->source()) : table_position();
  throw InputError(fmt::format("{}: {}", key_path(key), message), where, std::move(hint));
}

void TableReader::fail_key(std::string_view key, std::string_view message, std::string hint) const {
  throw InputError(fmt::format("{}: {}", key_path(key), message), key_position(key),
                   std::move(hint));
}

void TableReader::fail_table(std::string_view message, std::string hint) const {
  throw InputError(fmt::format("{}: {}", path_, message), table_position(), std::move(hint));
}

void TableReader::require(std::string_view key, std::string hint) const {
  if (!has(key)) {
    throw InputError(fmt::format("{}: missing required key", key_path(key)), table_position(),
                     std::move(hint));
  }
}

std::optional<double> TableReader::number(std::string_view key) const {
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  return number_of(*node, key_path(key));
}

std::optional<std::int64_t> TableReader::integer(std::string_view key) const {
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  return integer_of(*node, key_path(key));
}

std::optional<std::string> TableReader::string(std::string_view key) const {
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  return string_of(*node, key_path(key));
}

std::optional<bool> TableReader::boolean(std::string_view key) const {
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  if (const auto* b = node->as_boolean()) return b->get();
  fail(key, fmt::format("expected true or false, got {}", describe(*node)));
}

std::optional<std::vector<double>> TableReader::vector(std::string_view key,
                                                       std::size_t size) const {
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  return vector_of(*node, key_path(key), size);
}

std::optional<std::vector<std::string>> TableReader::strings(std::string_view key) const {
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  const auto* array = node->as_array();
  if (array == nullptr)
    fail(key, fmt::format("expected an array of strings, got {}", describe(*node)));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    out.push_back(string_of((*array)[i], fmt::format("{}[{}]", key_path(key), i)));
  }
  return out;
}

std::optional<std::string> TableReader::choice(std::string_view key,
                                               std::span<const std::string> allowed,
                                               std::string_view noun) const {
  auto value = string(key);
  if (value && std::find(allowed.begin(), allowed.end(), *value) == allowed.end()) {
    fail(key, fmt::format("unknown {} '{}'", noun, *value),
         suggestion_hint(*value, allowed, "expected one of"));
  }
  return value;
}

TableReader TableReader::sub(std::string_view key, std::string title) const {
  require(key);
  const auto* node = find(key);
  const auto* table = node->as_table();
  if (table == nullptr) fail(key, fmt::format("expected a table, got {}", describe(*node)));
  return TableReader(*table, key_path(key), title.empty() ? key_path(key) : std::move(title));
}

std::vector<TableReader> TableReader::tables(std::string_view key) const {
  const auto* node = find(key);
  if (node == nullptr) return {};
  const auto* array = node->as_array();
  if (array == nullptr) {
    fail(key, fmt::format("expected an array of tables, got {}", describe(*node)),
         node->is_table()
             ? fmt::format("write [[{}]] (double brackets) for each entry", key_path(key))
             : "");
  }
  std::vector<TableReader> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string path = fmt::format("{}[{}]", key_path(key), i);
    const auto* table = (*array)[i].as_table();
    if (table == nullptr) {
      fail_at((*array)[i], path, fmt::format("expected a table, got {}", describe((*array)[i])));
    }
    out.emplace_back(*table, path, path);
  }
  return out;
}

}  // namespace macromd
