#pragma once
// The options of `[[output.field]]`, `[[output.profile]]` and `[[output.probe]]` (docs/fields.md)
// read and checked against the scenario (box, species, length of the run). Every mistake is an
// InputError at the key's file:line:column: a cell size larger than the box or smaller than a
// tenth of the smallest sigma, an empty window, a window longer than the run, an unknown field
// or image name, a line or probe outside the box, an option of the wrong type.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "macromd/analysis/field_averager.hpp"
#include "macromd/render/field_map.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

// The names `fields = [...]` accepts.
[[nodiscard]] const std::vector<std::string>& known_field_groups();

struct FieldOutputSettings {
  std::string name = "fields";
  FieldAveragerSettings averager;
  FieldMapSettings maps;
};

struct ProfileSettings {
  std::string name = "profile";
  std::int64_t every = 1, samples = 1, min_samples = 1;
  std::vector<double> start, end;  // the line, sigma
  std::int64_t bins = 1;
  double width = 1.0;  // strip width (2D) or cylinder diameter (3D), sigma
  FieldSelection fields;
};

struct ProbeSettings {
  std::string name = "probe";
  std::int64_t every = 1, samples = 1, min_samples = 1;
  std::vector<std::vector<double>> points;
  double radius = 1.0;  // each probe is the disc (2D) or ball (3D) of this radius
  FieldSelection fields;
};

[[nodiscard]] FieldOutputSettings read_field_settings(const OutputSpec& spec,
                                                      const Scenario& scenario);
[[nodiscard]] ProfileSettings read_profile_settings(const OutputSpec& spec,
                                                    const Scenario& scenario);
[[nodiscard]] ProbeSettings read_probe_settings(const OutputSpec& spec, const Scenario& scenario);

}  // namespace macromd
