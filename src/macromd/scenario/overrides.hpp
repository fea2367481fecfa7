#pragma once
// Applying `--set key.path=value` to a parsed scenario document, before it is validated (so an
// overridden value is checked like any other, and a misspelt key is still an unknown key).
#include "macromd/scenario/parse.hpp"
#include "macromd/scenario/toml_reader.hpp"

namespace macromd {

// Path segments are table keys; inside an array of tables ([[body]]) a segment picks the
// element by its `name` (or default name "body2"), or by 0-based index; inside a plain array
// by index. Missing tables on the way are created. Values that are not TOML but a bare word
// (`open`, `run-2`) are taken as strings. Throws InputError at `--set <path>`.
void apply_override(toml::table& document, const Override& override);

}  // namespace macromd
