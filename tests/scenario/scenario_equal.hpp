#pragma once
// Field-by-field comparison of two Scenarios, ignoring where things were written (origins),
// how an import's file was spelt (`file`; `resolved_file` is compared) and whether a stage was
// given as a time: what to_resolved_toml promises to keep.
#include <gtest/gtest.h>

#include "macromd/scenario/scenario.hpp"

namespace macromd {

inline void expect_same_shape(const ShapeSpec& a, const ShapeSpec& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_EQ(a.center, b.center);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.inner_radius, b.inner_radius);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.point, b.point);
  EXPECT_EQ(a.normal, b.normal);
  ASSERT_EQ(a.parts.size(), b.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) expect_same_shape(a.parts[i], b.parts[i]);
}

inline void expect_same_outputs(const std::vector<OutputSpec>& a,
                                const std::vector<OutputSpec>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].format, b[i].format);
    EXPECT_EQ(a[i].every, b[i].every);
    EXPECT_EQ(a[i].columns, b[i].columns);
    EXPECT_EQ(a[i].options, b[i].options);
  }
}

inline void expect_same_scenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.simulation.name, b.simulation.name);
  EXPECT_EQ(a.simulation.dimension, b.simulation.dimension);
  EXPECT_EQ(a.simulation.seed, b.simulation.seed);
  EXPECT_EQ(a.simulation.timestep, b.simulation.timestep);
  EXPECT_EQ(a.simulation.skin, b.simulation.skin);
  EXPECT_EQ(a.simulation.cutoff, b.simulation.cutoff);
  EXPECT_EQ(a.simulation.min_start_distance, b.simulation.min_start_distance);
  EXPECT_EQ(a.simulation.allow_close_start, b.simulation.allow_close_start);

  ASSERT_EQ(a.stages.size(), b.stages.size());
  for (std::size_t i = 0; i < a.stages.size(); ++i) {
    EXPECT_EQ(a.stages[i].name, b.stages[i].name);
    EXPECT_EQ(a.stages[i].steps, b.stages[i].steps);
    EXPECT_EQ(a.stages[i].tools_move, b.stages[i].tools_move);
    EXPECT_EQ(a.stages[i].thermostat_temperature, b.stages[i].thermostat_temperature);
    EXPECT_EQ(a.stages[i].thermostat_every, b.stages[i].thermostat_every);
    EXPECT_EQ(a.stages[i].thermostat_type, b.stages[i].thermostat_type);
    EXPECT_EQ(a.stages[i].thermostat_damping, b.stages[i].thermostat_damping);
  }

  EXPECT_EQ(a.box.lo, b.box.lo);
  EXPECT_EQ(a.box.hi, b.box.hi);
  EXPECT_EQ(a.box.boundary, b.box.boundary);

  ASSERT_EQ(a.species.size(), b.species.size());
  for (std::size_t i = 0; i < a.species.size(); ++i) {
    EXPECT_EQ(a.species[i].name, b.species[i].name);
    EXPECT_EQ(a.species[i].mass, b.species[i].mass);
    EXPECT_EQ(a.species[i].epsilon, b.species[i].epsilon);
    EXPECT_EQ(a.species[i].sigma, b.species[i].sigma);
  }

  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_EQ(a.pairs[i].a, b.pairs[i].a);
    EXPECT_EQ(a.pairs[i].b, b.pairs[i].b);
    EXPECT_EQ(a.pairs[i].potential, b.pairs[i].potential);
    EXPECT_EQ(a.pairs[i].parameters, b.pairs[i].parameters);
    EXPECT_EQ(a.pairs[i].allow_short_cutoff, b.pairs[i].allow_short_cutoff);
  }

  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const BodySection& x = a.bodies[i];
    const BodySection& y = b.bodies[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.species, y.species);
    ASSERT_EQ(x.shape.has_value(), y.shape.has_value());
    if (x.shape) expect_same_shape(*x.shape, *y.shape);
    ASSERT_EQ(x.lattice.has_value(), y.lattice.has_value());
    if (x.lattice) {
      EXPECT_EQ(x.lattice->type, y.lattice->type);
      EXPECT_EQ(x.lattice->spacing, y.lattice->spacing);
      EXPECT_EQ(x.lattice->density, y.lattice->density);
      EXPECT_EQ(x.lattice->count, y.lattice->count);
      EXPECT_EQ(x.lattice->min_distance, y.lattice->min_distance);
      EXPECT_EQ(x.lattice->origin_point, y.lattice->origin_point);
    }
    ASSERT_EQ(x.import.has_value(), y.import.has_value());
    if (x.import) {
      EXPECT_EQ(x.import->format, y.import->format);
      EXPECT_EQ(x.import->resolved_file, y.import->resolved_file);
      EXPECT_EQ(x.import->species_map, y.import->species_map);
      EXPECT_EQ(x.import->velocities, y.import->velocities);
      EXPECT_EQ(x.import->types, y.import->types);
      EXPECT_EQ(x.import->ids, y.import->ids);
      EXPECT_EQ(x.import->masses, y.import->masses);
    }
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.temperature, y.temperature);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.start, y.start);
    EXPECT_EQ(x.stop, y.stop);
    EXPECT_EQ(x.allow_overlap, y.allow_overlap);
    ASSERT_EQ(x.bonds.has_value(), y.bonds.has_value());
    if (x.bonds) {
      EXPECT_EQ(x.bonds->factor, y.bonds->factor);
      EXPECT_EQ(x.bonds->stiffness, y.bonds->stiffness);
      EXPECT_EQ(x.bonds->damping, y.bonds->damping);
      EXPECT_EQ(x.bonds->break_strain, y.bonds->break_strain);
      EXPECT_EQ(x.bonds->exclude_lj, y.bonds->exclude_lj);
    }
  }

  ASSERT_EQ(a.gravity.size(), b.gravity.size());
  for (std::size_t i = 0; i < a.gravity.size(); ++i) {
    EXPECT_EQ(a.gravity[i].g, b.gravity[i].g);
    EXPECT_EQ(a.gravity[i].select.species, b.gravity[i].select.species);
    EXPECT_EQ(a.gravity[i].select.bodies, b.gravity[i].select.bodies);
  }
  ASSERT_EQ(a.drag.size(), b.drag.size());
  for (std::size_t i = 0; i < a.drag.size(); ++i) {
    EXPECT_EQ(a.drag[i].gamma, b.drag[i].gamma);
    EXPECT_EQ(a.drag[i].select.species, b.drag[i].select.species);
    EXPECT_EQ(a.drag[i].select.bodies, b.drag[i].select.bodies);
  }

  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    const WallSection& x = a.walls[i];
    const WallSection& y = b.walls[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.axis, y.axis);
    EXPECT_EQ(x.position, y.position);
    EXPECT_EQ(x.side, y.side);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.epsilon, y.epsilon);
    EXPECT_EQ(x.sigma, y.sigma);
    EXPECT_EQ(x.cutoff, y.cutoff);
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.start, y.start);
    EXPECT_EQ(x.stop, y.stop);
    EXPECT_EQ(x.species, y.species);
  }
  ASSERT_EQ(a.explosions.size(), b.explosions.size());
  for (std::size_t i = 0; i < a.explosions.size(); ++i) {
    const ExplosionSection& x = a.explosions[i];
    const ExplosionSection& y = b.explosions[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.time, y.time);
    expect_same_shape(x.region, y.region);
    EXPECT_EQ(x.center, y.center);
    EXPECT_EQ(x.energy, y.energy);
    EXPECT_EQ(x.mode, y.mode);
  }

  EXPECT_EQ(a.output.thermo, b.output.thermo);
  EXPECT_EQ(a.output.thermo_norm, b.output.thermo_norm);
  EXPECT_EQ(a.output.thermo_com, b.output.thermo_com);
  EXPECT_EQ(a.output.thermo_bodies, b.output.thermo_bodies);
  expect_same_outputs(a.output.trajectories, b.output.trajectories);
  expect_same_outputs(a.output.images, b.output.images);
  expect_same_outputs(a.output.fields, b.output.fields);
  expect_same_outputs(a.output.profiles, b.output.profiles);
  expect_same_outputs(a.output.probes, b.output.probes);
}

}  // namespace macromd
