#pragma once
// PNG heat maps of cell-averaged fields (docs/fields.md): one picture per listed field and
// window, `fields/<name>/<field>_<step, 9 digits>.png`. Each cell is a rectangle coloured by
// its value through a colour map (render/colormap.hpp); cells without a valid value are light
// grey. A colour bar with the range and the field's units, and a title with the scenario,
// field, step and time. `arrows`: the in-plane mean velocity as an arrow from each cell centre
// (every n-th cell when cells are smaller than 12 pixels), the longest arrow one cell spacing
// long. 3D grids are drawn as one slice of cells normal to `slice_axis` at `slice_position`
// (default: the box centre), in the two remaining axes in order (x-y, x-z or y-z).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "macromd/observe/field_sink.hpp"

namespace macromd {

struct FieldMapSettings {
  std::vector<std::string> images;  // column names (or "speed") drawn as heat maps
  bool arrows = false;              // velocity arrows over each map
  std::string colormap = "viridis";
  // The values at the colour bar's ends, the same for every window and every field drawn
  // (values outside are clamped to the ends); nullopt: each map's own minimum and maximum.
  std::optional<std::array<double, 2>> range;
  std::array<int, 2> size{800, 600};     // pixels
  int slice_axis = 2;                    // 3D: the axis normal to the drawn slice of cells
  std::optional<double> slice_position;  // 3D: where the slice cuts; default the box centre
};

// The values of one field over the drawn plane of cells: `width` x `height` values, row 0 at
// the bottom (the lower box face), and the in-plane velocity components when known.
struct FieldPlane {
  int width = 0, height = 0;
  std::array<int, 2> axes{0, 1};  // box axes along the picture's x and y
  std::array<double, 2> lo{}, hi{};
  std::vector<double> value, u, v;  // u, v empty without velocity
  // The window's walls (axis 0 or 1: the picture's x or y) and outlines (2D) in the plane.
  Overlays overlays;
};

// The plane of `field` (a column name, or "speed" = |velocity|) of a window.
[[nodiscard]] FieldPlane field_plane(const FieldWindow& window, const std::string& field,
                                     const FieldMapSettings& settings);

// The units of a field column in reduced units: "epsilon / k_B" for temperature, ...
[[nodiscard]] std::string field_units(const std::string& field, int dimension);

// A PNG (bytes) of the plane.
[[nodiscard]] std::string render_field_map(const FieldPlane& plane, const std::string& title,
                                           const std::string& label,
                                           const FieldMapSettings& settings, bool arrows);

class FieldMaps final : public FieldSink {
 public:
  FieldMaps(std::string dir, FieldMapSettings settings, std::string scenario_name);
  void write(const FieldWindow& window) override;

 private:
  std::string dir_;
  FieldMapSettings settings_;
  std::string scenario_name_;
  bool made_ = false;
};

}  // namespace macromd
