#include "macromd/scenario/output_options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "macromd/scenario/toml_parse.hpp"
#include "macromd/scenario/toml_reader.hpp"

namespace macromd {

OutputOptions::OutputOptions(const OutputSpec& spec, std::string label)
    : spec_(spec), label_(std::move(label)) {}

void OutputOptions::fail(const std::string& key, std::string_view message, std::string hint) const {
  throw InputError(fmt::format("{}.{}: {}", label_, key, message), spec_.origin.of(key),
                   std::move(hint));
}

const toml::node* OutputOptions::node(const std::string& key) {
  const auto it = spec_.options.find(key);
  if (it == spec_.options.end()) return nullptr;
  auto [slot, inserted] = parsed_.try_emplace(key);
  if (inserted) {
    try {
      slot->second = parse_toml("value = " + it->second);
    } catch (const toml::parse_error& e) {
      fail(key, fmt::format("cannot read '{}': {}", it->second, e.description()));
    }
  }
  return slot->second.get("value");
}

std::optional<std::string> OutputOptions::string(const std::string& key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_string()) fail(key, fmt::format("expected a string, got {}", describe(*n)));
  return n->as_string()->get();
}

std::optional<bool> OutputOptions::boolean(const std::string& key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_boolean()) fail(key, fmt::format("expected true or false, got {}", describe(*n)));
  return n->as_boolean()->get();
}

std::optional<std::int64_t> OutputOptions::integer(const std::string& key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_integer()) fail(key, fmt::format("expected an integer, got {}", describe(*n)));
  return n->as_integer()->get();
}

std::optional<double> OutputOptions::number(const std::string& key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const auto value = n->value<double>();  // integers are promoted
  if (!(n->is_number() && value && std::isfinite(*value)))
    fail(key, fmt::format("expected a finite number, got {}", describe(*n)));
  return *value;
}

namespace {

// The finite numbers of `a`, or nullopt if an element is not one.
std::optional<std::vector<double>> finite_numbers(const toml::array& a) {
  std::vector<double> out;
  for (const toml::node& e : a) {
    const auto value = e.value<double>();
    if (!(e.is_number() && value && std::isfinite(*value))) return std::nullopt;
    out.push_back(*value);
  }
  return out;
}

}  // namespace

std::optional<std::vector<double>> OutputOptions::numbers(const std::string& key,
                                                          std::size_t count) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  const std::string shape =
      count > 0 ? fmt::format("an array of {} numbers", count) : "an array of numbers";
  if (a == nullptr || (count > 0 && a->size() != count))
    fail(key, fmt::format("expected {}, got {}", shape,
                          a ? fmt::format("{} values", a->size()) : describe(*n)));
  auto out = finite_numbers(*a);
  if (!out) fail(key, fmt::format("expected {}, all finite", shape));
  return out;
}

std::optional<std::vector<double>> OutputOptions::shaped_numbers(const std::string& key,
                                                                 std::size_t count,
                                                                 std::string_view shape) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != count)
    fail(key, fmt::format("expected {}, got {}", shape,
                          a ? fmt::format("{} values", a->size()) : describe(*n)));
  std::vector<double> out;
  for (const toml::node& e : *a) {
    const auto value = e.value<double>();  // integers are promoted
    if (!(e.is_number() && value && std::isfinite(*value)))
      fail(key, fmt::format("expected {} with finite numbers, got {}", shape, describe(e)));
    out.push_back(*value);
  }
  return out;
}

std::optional<std::vector<std::string>> OutputOptions::strings(const std::string& key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of strings, got {}", describe(*n)));
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(key, fmt::format("expected strings, got {}", describe(e)));
    out.push_back(e.as_string()->get());
  }
  return out;
}

std::optional<std::vector<std::vector<double>>> OutputOptions::points(const std::string& key,
                                                                      std::size_t count) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  const std::string shape = fmt::format("an array of points, each {} numbers", count);
  if (a == nullptr) fail(key, fmt::format("expected {}, got {}", shape, describe(*n)));
  std::vector<std::vector<double>> out;
  for (const toml::node& e : *a) {
    const toml::array* p = e.as_array();
    std::optional<std::vector<double>> values;
    if (p != nullptr && p->size() == count) values = finite_numbers(*p);
    if (!values) fail(key, fmt::format("expected {}, got {}", shape, describe(e)));
    out.push_back(std::move(*values));
  }
  return out;
}

}  // namespace macromd
