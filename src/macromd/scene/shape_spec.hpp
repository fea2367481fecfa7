#pragma once
// What a shape and a lattice are made from (scene/shape.hpp, scene/fill.hpp): the values of a
// scenario's `shape` and `lattice` tables (docs/scenario.md), each remembering where it was
// written. Defined here, not in scenario/, so that scene knows nothing of the scenario file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "macromd/core/origin.hpp"

namespace macromd {

// A shape: a primitive, or a union/difference of shapes.
struct ShapeSpec {
  std::string type;  // rectangle, box, disc, sphere, ring, polygon, half-space, union, difference
  std::vector<double> lo, hi;                 // rectangle (2D), box (3D)
  std::vector<double> center;                 // disc, sphere, ring
  double radius = 0.0;                        // disc, sphere; outer radius of a ring
  double inner_radius = 0.0;                  // ring
  std::vector<std::vector<double>> vertices;  // polygon (2D), in order
  std::vector<double> point, normal;          // half-space: {x : (x - point) . normal <= 0}
  std::vector<ShapeSpec> parts;               // union: any; difference: first minus the rest
  Origin origin;
};

struct LatticeSpec {
  std::string type = "hex";           // hex, square (2D); fcc, bcc, sc (3D); random
  std::optional<double> spacing;      // nearest-neighbour distance
  std::optional<double> density;      // number density
  std::optional<std::int64_t> count;  // number of particles wanted in the shape
  double min_distance = 0.8;          // random only: closest allowed pair
  std::vector<double> origin_point;   // lattice origin; default: the shape's lower corner
  std::string rows = "x";             // hex only: the close-packed rows along x or along y
  Origin origin;
};

}  // namespace macromd
