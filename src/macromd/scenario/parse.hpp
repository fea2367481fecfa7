#pragma once
// Reading scenario files (TOML, via toml++): parse, apply `--set` overrides, check every key
// and value, fill defaults. Errors throw InputError at `file:line:column` naming the key, with
// a suggestion where one exists ("did you mean ...").
#include <string>
#include <string_view>
#include <vector>

#include "macromd/scenario/scenario.hpp"

namespace macromd {

// One `--set key.path=value` from the command line. The value is TOML (`0.5`, `[0, -0.5]`,
// `"open"`); array-of-tables elements are addressed by their name: `body.tool.velocity`,
// `stage.load.steps`, `species.metal.mass`.
struct Override {
  std::string path;
  std::string value;
};

// Parses `key.path=value`; throws InputError on a malformed argument.
[[nodiscard]] Override parse_override(std::string_view argument);

// Reads and validates the scenario at `path`, applying `overrides` in order first.
[[nodiscard]] Scenario load_scenario(const std::string& path,
                                     const std::vector<Override>& overrides = {});

// The same from text; `source_name` is used in error positions and `base_dir` to resolve
// relative import paths.
[[nodiscard]] Scenario parse_scenario(std::string_view text, const std::string& source_name,
                                      const std::string& base_dir,
                                      const std::vector<Override>& overrides = {});

// What a scenario takes from its imported files at load time ([box] from, import.masses; see
// io/import_resolution.hpp) needs their formats, which io/ knows and scenario/ may not include:
// io/import_resolution.cpp registers its function here when it is linked in. Without one, a
// scenario with `[box] from` is refused.
using ImportResolver = void (*)(Scenario&);
void set_import_resolver(ImportResolver resolver);

// The scenario with every default filled in, as TOML that load_scenario reads back to the same
// Scenario (imports by absolute path, stages by steps). Written as scenario.resolved.toml.
[[nodiscard]] std::string to_resolved_toml(const Scenario& scenario);

}  // namespace macromd
