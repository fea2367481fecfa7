#pragma once
#include <string>

namespace macromd {

// `macromd keys [PREFIX]`: every scenario key whose dotted path starts with `prefix`, from the
// schema (scenario/schema.hpp), with type, range, default and meaning. Throws InputError when
// no key starts with it.
int keys_command(const std::string& prefix);

}  // namespace macromd
