#pragma once
// The per-particle quantities a trajectory writer can put in a frame, and one frame gathered from
// the system in id order.
//
// Owned particles are re-sorted into cell order on every neighbour-list rebuild, so their index
// changes between frames; a frame lists them by ascending global id instead, so that particle k
// of one frame is particle k of the next (as long as none was lost) and readers that match atoms
// by position in the file (ASE, VTK) see stable particles.
//
// Quantities, in reduced units (trajectory column name: values per particle):
//   id               global id (integer)
//   species          index into species_names (integer); writers print the name or index + 1
//   group            index into group_names (integer)
//   position         x (D reals), at the whole step
//   velocity         whole-step v(n) = v(n - 1/2) + F(n)/(2m) dt (D reals)
//   force            F(n) (D reals)
//   kinetic_energy   1/2 m |v|^2 with the whole-step v
//   potential_energy sum of the particle's pair energies, each pair shared half and half
//   speed            |v|
//   virial           sum over the particle's pairs of r_ij (x) f_ij / 2, energy units,
//                    kSymComponents<D> reals: 2D xx yy xy; 3D xx yy zz xy xz yz
//   coordination     number of contacts (neighbours closer than the contact distance, 1.5 pair
//                    sigma by default; observe/damage.hpp), as a real
//   damage           fraction of its initial contacts the particle has lost, 0 ... 1
// coordination and damage come from the engine's DamageTracker (StepInfo::damage), which the
// run switches on when a trajectory asks for them.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "macromd/core/box.hpp"
#include "macromd/core/system.hpp"
#include "macromd/observe/observer.hpp"
#include "macromd/scenario/scenario.hpp"

namespace macromd {

enum class TrajectoryQuantity {
  kId,
  kSpecies,
  kGroup,
  kPosition,
  kVelocity,
  kForce,
  kKineticEnergy,
  kPotentialEnergy,
  kSpeed,
  kVirial,
  kCoordination,
  kDamage,
};

// The scenario's name of a quantity ("kinetic_energy").
[[nodiscard]] std::string_view column_name(TrajectoryQuantity q);

// Values per particle: 1 for scalars and the integer columns, D for vectors, kSymComponents<D>
// for the virial.
template <int D>
[[nodiscard]] int column_width(TrajectoryQuantity q);

// Whether a quantity is stored in ColumnValues::integer (id, species, group) rather than real.
[[nodiscard]] bool is_integer_column(TrajectoryQuantity q);

// Whether a quantity is only valid on a step tallied for observers (whole-step velocities,
// energies, virials); positions, forces, ids, species and groups are always valid.
[[nodiscard]] bool needs_state(TrajectoryQuantity q);
[[nodiscard]] bool needs_state(std::span<const TrajectoryQuantity> quantities);
// Whether a quantity comes from the contact analysis (coordination, damage): the run must
// track damage (the DamageTracking step operation) for a writer of it.
[[nodiscard]] bool needs_contacts(TrajectoryQuantity q);
[[nodiscard]] bool needs_contacts(std::span<const TrajectoryQuantity> quantities);

// The quantities named by a trajectory's `columns`, in the given order. Throws InputError at
// origin.of("columns") on a name that is not a column or a name given twice.
[[nodiscard]] std::vector<TrajectoryQuantity> parse_trajectory_columns(
    const std::vector<std::string>& names, const Origin& origin);

// `first` followed by the quantities of `rest` that `first` does not hold, in their order: a
// writer's own required columns, then the user's.
[[nodiscard]] std::vector<TrajectoryQuantity> with_required(
    std::vector<TrajectoryQuantity> first, std::span<const TrajectoryQuantity> rest);

// One column of a frame, particle-major: particle k's values are [k * width, (k + 1) * width).
struct ColumnValues {
  TrajectoryQuantity quantity;
  int width = 1;
  std::vector<std::int64_t> integer;  // id, species, group
  std::vector<double> real;           // everything else
};

// A column of D-vectors (position, velocity, force) with each particle's vector padded with
// zeros to three components: extxyz, VTK and LAMMPS dumps have 3-vectors, z = 0 in 2D.
template <int D>
[[nodiscard]] std::vector<double> three_components(const ColumnValues& column);

template <int D>
struct TrajectoryFrame {
  std::int64_t step = 0;
  double time = 0.0;
  Box<D> box;
  std::size_t n = 0;                       // owned particles
  std::vector<std::string> species_names;  // by species index
  std::vector<double> species_masses;      // by species index
  std::vector<std::string> group_names;    // by group index
  std::vector<ColumnValues> columns;       // in the order asked for

  // The column holding `q`, or nullptr.
  [[nodiscard]] const ColumnValues* find(TrajectoryQuantity q) const;
};

// Gathers the owned particles' values of `quantities`, sorted by id. `info.velocity` is read only
// when a quantity needs_state() (the engine fills it on those steps only).
template <int D>
[[nodiscard]] TrajectoryFrame<D> gather_frame(const System<D>& system, const StepInfo<D>& info,
                                              std::span<const TrajectoryQuantity> quantities);

}  // namespace macromd
