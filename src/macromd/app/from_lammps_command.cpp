// `macromd from-lammps IN_FILE [--out SCENARIO] [--var NAME=VALUE ...]`: a LAMMPS input script as
// a scenario (app/lammps_input.hpp, docs/from-lammps.md). The scenario is checked by
// reading it back before it is written, so what is written always loads.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "macromd/app/commands.hpp"
#include "macromd/app/lammps_input.hpp"
#include "macromd/core/error.hpp"
#include "macromd/io/atomic_file.hpp"
#include "macromd/scenario/parse.hpp"

namespace macromd {

int from_lammps_command(const FromLammpsOptions& options) {
  std::map<std::string, std::string> variables;
  for (const std::string& v : options.variables) {
    const std::size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(fmt::format("--var '{}': expected NAME=VALUE", v));
    variables[v.substr(0, eq)] = v.substr(eq + 1);
  }
  namespace fs = std::filesystem;
  const fs::path out = options.out.empty() ? fs::path() : fs::absolute(options.out);
  const std::string dir = out.empty() ? fs::current_path().string() : out.parent_path().string();
  const LammpsTranslation translation =
      translate_lammps_input(options.input, variables, dir, options.statistical);
  const std::string& text = translation.scenario;
  for (const std::string& warning : translation.warnings) std::cerr << warning << '\n';
  if (translation.data) {
    const std::string data = (fs::path(dir) / translation.data_name).string();
    write_lammps_data(data, *translation.data);
    std::cerr << "wrote the atoms the script makes to " << data << '\n';
  }
  const Scenario check = parse_scenario(text, out.empty() ? "<from-lammps>" : out.string(), dir);
  for (const std::string& warning : check.warnings) std::cerr << warning << '\n';
  if (out.empty()) {
    std::cout << text;
  } else {
    write_file_atomically(out.string(), text);
  }
  return 0;
}

}  // namespace macromd
