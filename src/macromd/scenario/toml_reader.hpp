#pragma once
// Typed reading of one TOML table of a scenario. Every accessor checks the type of what was
// written and throws InputError at its `file:line:column`, naming it by its full path
// ("body 'slab'.lattice.spacing: must be > 0, got -1"). Values that came from a `--set`
// argument carry that argument as their file, so their errors point at the command line.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#ifndef TOML_EXCEPTIONS
#define TOML_EXCEPTIONS 1
#endif
#include <toml++/toml.h>

#include "macromd/core/error.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// The file name given to toml::parse for a `--set` value: "--set body.tool.velocity".
[[nodiscard]] std::string override_source(std::string_view path);

// `file:line:column` of a node or key; for a `--set` value the argument, without line.
[[nodiscard]] SourcePosition position_of(const toml::source_region& region);

// What a node is, for "expected ..., got <this>": "a string", "2.5", "an array", "true".
[[nodiscard]] std::string describe(const toml::node& node);

// Throws "<path>: <message>" at the node's position.
[[noreturn]] void fail_at(const toml::node& node, std::string_view path, std::string_view message,
                          std::string hint = {});

// A number (integers are promoted), finite; an integer (a float is an error); a string.
[[nodiscard]] double number_of(const toml::node& node, std::string_view path);
[[nodiscard]] std::int64_t integer_of(const toml::node& node, std::string_view path);
[[nodiscard]] std::string string_of(const toml::node& node, std::string_view path);
// An array of exactly `size` numbers.
[[nodiscard]] std::vector<double> vector_of(const toml::node& node, std::string_view path,
                                            std::size_t size);

class TableReader {
 public:
  // `path` names the table's keys in messages ("simulation", "body 'slab'.shape"; "" for the
  // document root); `title` names the table itself ("[simulation]", "body 'slab'.shape").
  TableReader(const toml::table& table, std::string path, std::string title);

  // Names the table anew once its `name` key is known: "body[1]" becomes "body 'slab'".
  void rename(std::string path);

  // Throws at the first key (in file order) that is not in `allowed`, suggesting the closest.
  void allow_only(std::span<const std::string> allowed) const;

  [[nodiscard]] const toml::table& table() const { return *table_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string key_path(std::string_view key) const;
  [[nodiscard]] const toml::node* find(std::string_view key) const;
  [[nodiscard]] bool has(std::string_view key) const { return find(key) != nullptr; }
  // Keys present, in file order.
  [[nodiscard]] std::vector<std::string> keys() const;

  [[nodiscard]] SourcePosition table_position() const;
  // Where the key was written (or its `--set` argument); the table's position when absent.
  [[nodiscard]] SourcePosition key_position(std::string_view key) const;
  // Every present key's position, for errors found after parsing.
  [[nodiscard]] Origin origin() const;

  // Throws "<path>.<key>: <message>" at the key's value (fail) or at the key itself (fail_key,
  // for keys that should not be there at all).
  [[noreturn]] void fail(std::string_view key, std::string_view message,
                         std::string hint = {}) const;
  [[noreturn]] void fail_key(std::string_view key, std::string_view message,
                             std::string hint = {}) const;
  [[noreturn]] void fail_table(std::string_view message, std::string hint = {}) const;
  void check(bool ok, std::string_view key, std::string_view message, std::string hint = {}) const {
    if (!ok) fail(key, message, std::move(hint));
  }
  // Throws "<path>.<key>: missing required key" at the table when absent.
  void require(std::string_view key, std::string hint = {}) const;

  // Each is empty when the key is absent, and throws when it has the wrong type.
  [[nodiscard]] std::optional<double> number(std::string_view key) const;
  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view key) const;
  [[nodiscard]] std::optional<std::string> string(std::string_view key) const;
  [[nodiscard]] std::optional<bool> boolean(std::string_view key) const;
  [[nodiscard]] std::optional<std::vector<double>> vector(std::string_view key,
                                                          std::size_t size) const;
  [[nodiscard]] std::optional<std::vector<std::string>> strings(std::string_view key) const;
  // A string from `allowed`; otherwise "unknown <noun> '<value>'" with a suggestion.
  [[nodiscard]] std::optional<std::string> choice(std::string_view key,
                                                  std::span<const std::string> allowed,
                                                  std::string_view noun) const;

  // The table at `key` (a [section] or an inline table); throws if absent or not a table.
  [[nodiscard]] TableReader sub(std::string_view key, std::string title = {}) const;
  // The tables of an array of tables ([[key]] or [{...}, ...]), named "<key>[i]"; empty when
  // the key is absent.
  [[nodiscard]] std::vector<TableReader> tables(std::string_view key) const;

 private:
  const toml::table* table_;
  std::string path_;
  std::string title_;
};

}  // namespace macromd
