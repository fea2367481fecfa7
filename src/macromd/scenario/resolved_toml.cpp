// to_resolved_toml: a scenario with every default written out, as a TOML file that parses back
// to the same Scenario (a run directory's scenario.resolved.toml). Written by hand rather than
// through toml++ so that every float keeps its exact value and its float type (`1.0`).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "macromd/scenario/parse.hpp"
#include "macromd/scenario/toml_text.hpp"

namespace macromd {

namespace {

std::string shape_text(const ShapeSpec& shape) {
  std::string out = fmt::format("{{ type = {}", toml_string(shape.type));
  const std::string& type = shape.type;
  if (type == "rectangle" || type == "box") {
    out += fmt::format(", lo = {}, hi = {}", toml_floats(shape.lo), toml_floats(shape.hi));
  } else if (type == "disc" || type == "sphere" || type == "ring") {
    out += fmt::format(", center = {}, radius = {}", toml_floats(shape.center),
                       toml_float(shape.radius));
    if (type == "ring") out += fmt::format(", inner_radius = {}", toml_float(shape.inner_radius));
  } else if (type == "polygon") {
    out += ", vertices = [";
    for (std::size_t i = 0; i < shape.vertices.size(); ++i) {
      if (i > 0) out += ", ";
      out += toml_floats(shape.vertices[i]);
    }
    out += "]";
  } else if (type == "half-space") {
    out += fmt::format(", point = {}, normal = {}", toml_floats(shape.point),
                       toml_floats(shape.normal));
  } else {  // union, difference
    out += ", parts = [";
    for (std::size_t i = 0; i < shape.parts.size(); ++i) {
      if (i > 0) out += ", ";
      out += shape_text(shape.parts[i]);
    }
    out += "]";
  }
  return out + " }";
}

std::string lattice_text(const LatticeSpec& lattice) {
  std::string out = fmt::format("{{ type = {}", toml_string(lattice.type));
  if (lattice.spacing) out += fmt::format(", spacing = {}", toml_float(*lattice.spacing));
  if (lattice.density) out += fmt::format(", density = {}", toml_float(*lattice.density));
  if (lattice.count) out += fmt::format(", count = {}", *lattice.count);
  if (lattice.type == "random") {
    out += fmt::format(", min_distance = {}", toml_float(lattice.min_distance));
  }
  if (!lattice.origin_point.empty()) {
    out += fmt::format(", origin = {}", toml_floats(lattice.origin_point));
  }
  if (lattice.rows != "x") out += fmt::format(", rows = {}", toml_string(lattice.rows));
  return out + " }";
}

std::string import_text(const ImportSpec& spec) {
  std::string map;
  for (const auto& [label, species] : spec.species_map) {
    map += fmt::format("{}{} = {}", map.empty() ? " " : ", ", toml_string(label),
                       toml_string(species));
  }
  if (!map.empty()) map += ' ';
  std::string selection;
  if (!spec.types.empty()) selection += fmt::format(", types = [{}]", fmt::join(spec.types, ", "));
  if (!spec.ids.empty()) {
    selection += ", ids = [";
    for (std::size_t i = 0; i < spec.ids.size(); ++i)
      selection += fmt::format("{}[{}, {}]", i ? ", " : "", spec.ids[i].first, spec.ids[i].second);
    selection += "]";
  }
  if (spec.format == "lammps-data")
    selection += fmt::format(", masses = {}", toml_string(spec.masses));
  // Written only when set, so that the resolved text of older scenarios stays as it was.
  if (spec.keep_ids) selection += ", keep_ids = true";
  if (spec.unwrap) selection += ", unwrap = true";
  if (!spec.bond_types.empty()) {
    selection += ", bond_types = {";
    for (const auto& [type, b] : spec.bond_types) {
      std::string values;
      const auto add = [&values](std::string text) {
        values += (values.empty() ? "" : ", ") + text;
      };
      if (b.stiffness) add(fmt::format("stiffness = {}", toml_float(*b.stiffness)));
      if (b.rest_length) add(fmt::format("rest_length = {}", toml_float(*b.rest_length)));
      add(fmt::format("damping = {}", toml_float(b.damping)));
      if (b.break_strain) add(fmt::format("break_strain = {}", toml_float(*b.break_strain)));
      add(fmt::format("exclude_lj = {}", b.exclude_lj));
      selection += fmt::format("{} \"{}\" = {{ {} }}",
                               type == spec.bond_types.begin()->first ? "" : ",", type, values);
    }
    selection += " }";
  }
  return fmt::format("{{ format = {}, file = {}, species_map = {{{}}}, velocities = {}{} }}",
                     toml_string(spec.format), toml_string(spec.resolved_file), map,
                     spec.velocities, selection);
}

std::string bonds_text(const BondSpec& bonds) {
  std::string out =
      fmt::format("{{ factor = {}, stiffness = {}, damping = {}", toml_float(bonds.factor),
                  toml_float(bonds.stiffness), toml_float(bonds.damping));
  if (bonds.break_strain)
    out += fmt::format(", break_strain = {}", toml_float(*bonds.break_strain));
  if (!bonds.join.empty()) out += fmt::format(", join = {}", toml_strings(bonds.join));
  return out + fmt::format(", exclude_lj = {} }}", bonds.exclude_lj);
}

// The selection keys of an external field; absent ones keep their meaning (every species,
// every free body), which no explicit list could say.
std::string selection_text(const SelectionSpec& select) {
  std::string out;
  if (!select.species.empty()) out += fmt::format("species = {}\n", toml_strings(select.species));
  if (!select.bodies.empty()) out += fmt::format("bodies = {}\n", toml_strings(select.bodies));
  return out;
}

void append_outputs(std::string& out, std::string_view table, std::string_view columns_key,
                    const std::vector<OutputSpec>& specs, bool single_column) {
  for (const auto& spec : specs) {
    out += fmt::format("\n[[output.{}]]\nformat = {}\nevery = {}\n", table,
                       toml_string(spec.format), spec.every);
    out +=
        fmt::format("{} = {}\n", columns_key,
                    single_column ? toml_string(spec.columns.at(0)) : toml_strings(spec.columns));
    for (const auto& [key, text] : spec.options) out += fmt::format("{} = {}\n", key, text);
  }
}

// Outputs whose options their writer checks (fields, profiles, probes): `every`, then each
// option as written (TOML text).
void append_checked_later(std::string& out, std::string_view table,
                          const std::vector<OutputSpec>& specs) {
  for (const auto& spec : specs) {
    out += fmt::format("\n[[output.{}]]\nevery = {}\n", table, spec.every);
    for (const auto& [key, text] : spec.options) out += fmt::format("{} = {}\n", key, text);
  }
}

// [units] as written: the direct style, or the described body with its values.
std::string units_text(const UnitsSection& u) {
  std::string out = "\n[units]\n";
  const auto line = [&out](const char* key, const std::optional<double>& value) {
    if (value) out += fmt::format("{} = {}\n", key, toml_float(*value));
  };
  if (u.direct()) {
    line("sigma", u.sigma);
    line("epsilon", u.epsilon);
    line("mass", u.mass);
  } else {
    out += fmt::format("body = {}\n", toml_string(u.body));
    if (u.size.size() == 1) out += fmt::format("size = {}\n", toml_float(u.size[0]));
    if (u.size.size() > 1) out += fmt::format("size = {}\n", toml_floats(u.size));
    line("spacing", u.spacing);
    line("density", u.density);
    line("sound_speed", u.sound_speed);
    line("youngs_modulus", u.youngs_modulus);
  }
  line("thickness", u.thickness);
  return out;
}

}  // namespace

std::string to_resolved_toml(const Scenario& s) {
  std::string out =
      "# Resolved scenario: every default written out; reads back to the same scenario.\n";
  const SimulationSection& sim = s.simulation;
  out += fmt::format(
      "\n[simulation]\nname = {}\ndimension = {}\nseed = {}\ntimestep = {}\nskin = {}\n"
      "cutoff = {}\nmin_start_distance = {}\nallow_close_start = {}\n",
      toml_string(sim.name), sim.dimension, sim.seed, toml_float(sim.timestep),
      toml_float(sim.skin), toml_float(sim.cutoff), toml_float(sim.min_start_distance),
      sim.allow_close_start);
  // Written only when set, so that the resolved file of every earlier scenario is unchanged.
  if (sim.perturb > 0.0) out += fmt::format("perturb = {}\n", toml_float(sim.perturb));

  out += fmt::format("\n[box]\nlo = {}\nhi = {}\nboundary = {}\n", toml_floats(s.box.lo),
                     toml_floats(s.box.hi), toml_strings(s.box.boundary));

  for (const auto& sp : s.species) {
    out += fmt::format("\n[[species]]\nname = {}\nmass = {}\nepsilon = {}\nsigma = {}\n",
                       toml_string(sp.name), toml_float(sp.mass), toml_float(sp.epsilon),
                       toml_float(sp.sigma));
  }

  for (const auto& p : s.pairs) {
    out += fmt::format("\n[[pair]]\nspecies = {}\n", toml_strings({p.a, p.b}));
    if (p.potential != "lj") out += fmt::format("potential = {}\n", toml_string(p.potential));
    for (const auto& [key, value] : p.parameters)
      out += fmt::format("{} = {}\n", key, toml_float(value));
    if (p.allow_short_cutoff) out += "allow_short_cutoff = true\n";
  }

  for (const auto& st : s.stages) {
    // The time as a comment, from the steps (not the time as written), so that the text is the
    // same when read back and resolved again.
    out += fmt::format("\n[[stage]]\nname = {}\nsteps = {}  # time {:.6g}\n", toml_string(st.name),
                       st.steps, static_cast<double>(st.steps) * sim.timestep);
    out += fmt::format("tools_move = {}\n", st.tools_move);
    const std::string bodies =
        st.thermostat_bodies.empty()
            ? std::string()
            : fmt::format(", bodies = {}", toml_strings(st.thermostat_bodies));
    if (st.thermostat_type == "langevin") {
      out += fmt::format("thermostat = {{ type = \"langevin\", temperature = {}, damping = {} }}\n",
                         toml_float(st.thermostat_temperature), toml_float(st.thermostat_damping));
    } else if (st.thermostat_every > 0) {
      out += fmt::format("thermostat = {{ temperature = {}, every = {}{} }}\n",
                         toml_float(st.thermostat_temperature), st.thermostat_every, bodies);
    }
  }

  for (const auto& b : s.bodies) {
    out += fmt::format("\n[[body]]\nname = {}\n", toml_string(b.name));
    if (b.import) {
      out += fmt::format("import = {}\n", import_text(*b.import));
    } else {
      out += fmt::format("species = {}\n", toml_string(b.species));
      if (b.shape) out += fmt::format("shape = {}\n", shape_text(*b.shape));
      if (b.lattice) out += fmt::format("lattice = {}\n", lattice_text(*b.lattice));
    }
    out += fmt::format("velocity = {}\n", toml_floats(b.velocity));
    if (b.role == "free") out += fmt::format("temperature = {}\n", toml_float(b.temperature));
    out += fmt::format("role = {}\n", toml_string(b.role));
    if (b.role == "tool") {
      out += fmt::format("start = {}\n", toml_float(b.start));
      if (b.stop) out += fmt::format("stop = {}\n", toml_float(*b.stop));
    }
    out += fmt::format("allow_overlap = {}\n", b.allow_overlap);
    if (b.bonds) out += fmt::format("bonds = {}\n", bonds_text(*b.bonds));
  }

  for (const auto& g : s.gravity) {
    out += fmt::format("\n[[gravity]]\ng = {}\n", toml_floats(g.g));
    out += selection_text(g.select);
  }
  for (const auto& d : s.drag) {
    out += fmt::format("\n[[drag]]\ngamma = {}\n", toml_float(d.gamma));
    out += selection_text(d.select);
  }

  for (const auto& w : s.walls) {
    out +=
        fmt::format("\n[[wall]]\nname = {}\naxis = \"{}\"\nposition = {}\nside = {}\nkind = {}\n",
                    toml_string(w.name), "xyz"[w.axis], toml_float(w.position), toml_string(w.side),
                    toml_string(w.kind));
    if (w.kind != "reflecting") {
      out += fmt::format("epsilon = {}\nsigma = {}\n", toml_float(w.epsilon), toml_float(w.sigma));
      if (w.cutoff) out += fmt::format("cutoff = {}\n", toml_float(*w.cutoff));
    }
    out += fmt::format("velocity = {}\nstart = {}\n", toml_float(w.velocity), toml_float(w.start));
    if (w.stop) out += fmt::format("stop = {}\n", toml_float(*w.stop));
    if (!w.species.empty()) out += fmt::format("species = {}\n", toml_strings(w.species));
  }
  for (const auto& e : s.explosions) {
    out += fmt::format("\n[[explosion]]\nname = {}\ntime = {}\nregion = {}\n", toml_string(e.name),
                       toml_float(e.time), shape_text(e.region));
    if (e.mode == "radial") out += fmt::format("center = {}\n", toml_floats(e.center));
    out += fmt::format("energy = {}\nmode = {}\n", toml_float(e.energy), toml_string(e.mode));
  }

  out += fmt::format("\n[output]\nthermo = {}\n", s.output.thermo);
  out += fmt::format("contact_distance = {}\nfragments = {}\n",
                     toml_float(s.output.contact_distance), s.output.fragments);
  out += fmt::format("thermo_norm = {}\nthermo_com = {}\n", toml_string(s.output.thermo_norm),
                     toml_string(s.output.thermo_com));
  if (!s.output.thermo_bodies.empty())
    out += fmt::format("thermo_bodies = {}\n", toml_strings(s.output.thermo_bodies));
  append_outputs(out, "trajectory", "columns", s.output.trajectories, false);
  append_outputs(out, "image", "color_by", s.output.images, true);
  append_checked_later(out, "field", s.output.fields);
  append_checked_later(out, "profile", s.output.profiles);
  append_checked_later(out, "probe", s.output.probes);
  out += fmt::format("\n[output.checkpoint]\nevery = {}\nminutes = {}\nkeep = {}\n",
                     s.output.checkpoint.every, toml_float(s.output.checkpoint.minutes),
                     s.output.checkpoint.keep);
  if (s.units) out += units_text(*s.units);
  return out;
}

}  // namespace macromd
