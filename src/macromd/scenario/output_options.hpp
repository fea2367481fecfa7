#pragma once
// The options of an output that its writer checks (trajectories, images, fields, profiles,
// probes): the parser keeps each as TOML text (OutputSpec::options; which keys, says
// scenario/schema.cpp); this reads them back, typed, and throws InputError at the position where
// the key was written, naming it `<label>.<key>`. The one reader of OutputSpec::options.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#ifndef TOML_EXCEPTIONS
#define TOML_EXCEPTIONS 1
#endif
#include <toml++/toml.h>

#include "macromd/scenario/scenario.hpp"

namespace macromd {

class OutputOptions {
 public:
  // `label` names the output in messages: "output.field 'fields'".
  OutputOptions(const OutputSpec& spec, std::string label);

  [[noreturn]] void fail(const std::string& key, std::string_view message,
                         std::string hint = {}) const;
  void check(bool ok, const std::string& key, std::string_view message,
             std::string hint = {}) const {
    if (!ok) fail(key, message, std::move(hint));
  }
  [[nodiscard]] bool has(const std::string& key) const { return spec_.options.contains(key); }

  // Each is empty when the key is absent, and throws when it has the wrong type.
  [[nodiscard]] const toml::node* node(const std::string& key);
  [[nodiscard]] std::optional<std::string> string(const std::string& key);
  [[nodiscard]] std::optional<bool> boolean(const std::string& key);
  [[nodiscard]] std::optional<std::int64_t> integer(const std::string& key);
  [[nodiscard]] std::optional<double> number(const std::string& key);  // finite
  // An array of finite numbers; exactly `count` of them unless count is 0.
  [[nodiscard]] std::optional<std::vector<double>> numbers(const std::string& key,
                                                           std::size_t count);
  // The same, where messages show the expected form `shape` ("[lo, hi]") instead.
  [[nodiscard]] std::optional<std::vector<double>> shaped_numbers(const std::string& key,
                                                                  std::size_t count,
                                                                  std::string_view shape);
  [[nodiscard]] std::optional<std::vector<std::string>> strings(const std::string& key);
  // An array of arrays of `count` finite numbers each (points).
  [[nodiscard]] std::optional<std::vector<std::vector<double>>> points(const std::string& key,
                                                                       std::size_t count);

 private:
  const OutputSpec& spec_;
  std::string label_;
  std::map<std::string, toml::table> parsed_;
};

}  // namespace macromd
