#include "macromd/scenario/sweep_section.hpp"

#include <fmt/format.h>

#include <set>
#include <sstream>

#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/toml_reader.hpp"

namespace macromd {
namespace {

const std::vector<std::string> kSweepKeys = schema_keys("sweep");

// A value as toml++ prints it, which reads back as the same value in a --set.
std::string text_of(const toml::node& node) {
  std::ostringstream text;
  node.visit([&text](const auto& value) { text << value; });
  return text.str();
}

}  // namespace

std::vector<SweepSection> read_sweep_sections(const TableReader& root) {
  std::vector<SweepSection> out;
  if (!root.has("sweep")) return out;
  std::set<std::string> names;
  for (const TableReader& t : root.tables("sweep")) {
    t.allow_only(kSweepKeys);
    t.require("name", "name = \"sizes\" (macromd sweep FILE --series sizes)");
    t.require("set", "[sweep.set] with \"key\" = [value1, value2, ...] lists");
    SweepSection s;
    s.name = *t.string("name");
    t.check(!s.name.empty(), "name", "must not be empty");
    t.check(names.insert(s.name).second, "name", fmt::format("a second sweep '{}'", s.name),
            "give each [[sweep]] its own name");
    const TableReader set = t.sub("set");
    std::size_t runs = 0;
    for (const std::string& key : set.keys()) {
      const toml::array* list = set.find(key)->as_array();
      if (list == nullptr)
        set.fail(key, "expected a list with one value per run", "\"key\" = [value1, value2]");
      if (list->size() < 2)
        set.fail(key, fmt::format("has {} value(s): a sweep compares at least two", list->size()));
      if (runs == 0) runs = list->size();
      if (list->size() != runs)
        set.fail(key, fmt::format("has {} values, the first list {}: zipped lists must have the "
                                  "same length",
                                  list->size(), runs));
      SweepList l;
      l.key = key;
      for (const toml::node& v : *list) l.values.push_back(text_of(v));
      s.sets.push_back(std::move(l));
    }
    if (s.sets.empty()) set.fail_table("needs at least one \"key\" = [values] list");
    const auto numbers = [&](const char* key) {
      std::vector<double> out;
      if (!t.has(key)) return out;
      const toml::array* list = t.find(key)->as_array();
      if (list == nullptr || list->size() != runs)
        t.fail(key, fmt::format("expected {} numbers, one per run", runs));
      for (const toml::node& v : *list) {
        const auto number = v.value<double>();
        if (!number) t.fail(key, "expected numbers");
        out.push_back(*number);
      }
      return out;
    };
    s.x = numbers("x");
    s.curve_divisor = numbers("curve_divisor");
    for (const double d : s.curve_divisor)
      t.check(d > 0.0, "curve_divisor", fmt::format("must be > 0, got {}", d));
    s.curve_time_divisor = numbers("curve_time_divisor");
    for (const double d : s.curve_time_divisor)
      t.check(d > 0.0, "curve_time_divisor", fmt::format("must be > 0, got {}", d));
    s.curves = t.strings("curves").value_or(std::vector<std::string>{});
    s.x_label = t.string("x_label").value_or("");
    s.plot = t.strings("plot").value_or(std::vector<std::string>{});
    for (const std::string& entry : s.plot) {
      const std::size_t colon = entry.find(':');
      const std::string prefix = colon == std::string::npos ? "" : entry.substr(0, colon);
      t.check(colon == std::string::npos || prefix == "min" || prefix == "max", "plot",
              fmt::format("'{}': the prefix must be min: or max:", entry),
              "\"body.projectile.com_y\", \"min:body.projectile.com_y\"");
      t.check(!entry.empty() && entry.back() != ':', "plot",
              fmt::format("'{}' names no column", entry));
    }
    s.plot_label = t.string("plot_label").value_or("");
    s.origin = t.origin();
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace macromd
