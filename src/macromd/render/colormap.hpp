#pragma once
// Colours of snapshots (render/ draws PNG snapshots, colour maps and movies; it reads plain
// arrays and knows no physics).
//
// Three continuous maps turn a quantity scaled to t in [0, 1] into a colour:
//   viridis, magma - perceptually uniform sequential maps (lightness grows monotonically with
//                    t, readable in grey and by colour-blind viewers), for a quantity that runs
//                    from low to high: speed, kinetic energy;
//   diverging      - Moreland's "smooth cool-warm" (blue - light grey - red), for a signed
//                    quantity around zero (potential energy, a velocity component).
// A fixed categorical palette of kPaletteSize colours tells species and groups apart, and two
// greys, outside the palette, mark particles whose motion is prescribed (tools and fixed groups)
// whatever the colouring, as in the paper's figures where the tool is a dark block.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace macromd {

struct Rgb {  // sRGB components in [0, 1]
  double r = 0.0, g = 0.0, b = 0.0;
  friend constexpr bool operator==(const Rgb&, const Rgb&) = default;
};

// The 8-bit opaque pixel cairo stores for `c`: 0xffRRGGBB, each channel rounded to nearest.
[[nodiscard]] std::uint32_t pack(const Rgb& c);

class Colormap {
 public:
  // "viridis", "magma" or "diverging"; nullopt for any other name.
  [[nodiscard]] static std::optional<Colormap> named(std::string_view name);
  [[nodiscard]] static std::span<const std::string_view> names();

  // Colour at t, linearly interpolated between the tabulated entries; t is clamped to [0, 1]
  // and NaN gives the t = 0 colour.
  [[nodiscard]] Rgb operator()(double t) const;
  [[nodiscard]] std::string_view name() const { return name_; }
  // Whether the map is meant for values centred on zero (an automatic range is then
  // symmetric, so that zero falls on the neutral middle colour).
  [[nodiscard]] bool diverging() const { return diverging_; }

 private:
  Colormap(std::string_view name, std::span<const Rgb> table, bool diverging)
      : name_(name), table_(table), diverging_(diverging) {}
  std::string_view name_;
  std::span<const Rgb> table_;
  bool diverging_;
};

inline constexpr int kPaletteSize = 10;
// Colour of category `index` (a species or group index), repeating after kPaletteSize; a
// negative index gives the colour of index 0.
[[nodiscard]] Rgb categorical_color(int index);

// Particles of a kinematic group (a tool): dark grey. Of a fixed group: mid grey with a darker
// rim. Neither grey is in the categorical palette.
inline constexpr Rgb kToolColor{0.25, 0.25, 0.25};
inline constexpr Rgb kFixedColor{0.66, 0.66, 0.66};
inline constexpr Rgb kFixedRimColor{0.30, 0.30, 0.30};
// A particle whose quantity is not finite (NaN, inf).
inline constexpr Rgb kInvalidColor{0.0, 0.0, 0.0};

}  // namespace macromd
