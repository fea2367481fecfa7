// libFuzzer target: the scenario parser with --set overrides. The input is a scenario file;
// each of its lines that starts with "#set " (a TOML comment, so the file stays the same) is
// also given as an override, `#set stage.0.steps=5` as `--set stage.0.steps=5`. Bad input must
// end in an InputError (exit 2 with a position); anything else escaping is a bug.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "macromd/core/error.hpp"
#include "macromd/scenario/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<macromd::Override> overrides;
    for (std::size_t at = 0; at < text.size();) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      const std::string_view line = text.substr(at, end - at);
      if (line.starts_with("#set ")) overrides.push_back(macromd::parse_override(line.substr(5)));
      at = end + 1;
    }
    const macromd::Scenario s =
        macromd::parse_scenario(text, "fuzz.toml", "/nonexistent-macromd-fuzz", overrides);
    (void)macromd::to_resolved_toml(s);
  } catch (const macromd::InputError&) {
  }
  return 0;
}
