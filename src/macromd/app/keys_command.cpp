// `macromd keys [PREFIX]`: the scenario keys from the schema (scenario/schema.cpp), with type,
// range, default, meaning and the code that reads each; docs/scenario.md has the same tables.
#include "macromd/app/keys_command.hpp"

#include <fmt/format.h>

#include "macromd/core/error.hpp"
#include "macromd/scenario/schema.hpp"
#include "macromd/scenario/suggest.hpp"

namespace macromd {

int keys_command(const std::string& prefix) {
  const std::string text = describe_schema(prefix);
  if (text.empty())
    throw InputError(fmt::format("no scenario key starts with '{}'", prefix), {},
                     suggestion_hint(prefix, schema_top_sections(), "sections"));
  fmt::print("{}", text);
  return 0;
}

}  // namespace macromd
