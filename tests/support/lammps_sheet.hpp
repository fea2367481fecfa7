#pragma once
// The bonded sheet that two LAMMPS cross-checks share (tests/app/lammps_bonds_test.cpp imports
// its data file, tests/app/from_lammps_inputs_test.cpp translates its run script): a 2D hex
// sheet with harmonic bonds to its neighbours, its top rows pinned, falling under gravity with
// drag. The set-up script writes sheet.data; the run script reads it, runs 200 steps with every
// thermo row at full precision and dumps the final positions with their image flags.

namespace macromd::testing_lammps {

inline constexpr const char* kBondedSheetSetup = R"(units lj
dimension 2
boundary p f p
atom_style bond
lattice hex 0.9
region box block 0 12 0 12 -0.5 0.5
create_box 2 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 20
region sheet block 0 12 4 9.2 -0.5 0.5
create_atoms 1 region sheet
region top block INF INF 8.6 INF INF INF
group top region top
set group top type 2
mass * 1.0
pair_style lj/cut 2.5
pair_coeff * * 1.0 1.0
bond_style harmonic
bond_coeff 1 50.0 1.0
special_bonds lj 0 1 1
create_bonds many all all 1 0.9 1.2
group free subtract all top
velocity free create 0.3 4321 loop geom
write_data sheet.data
)";

inline constexpr const char* kBondedSheetRun = R"(units lj
dimension 2
boundary p f p
atom_style bond
pair_style lj/cut 2.5
bond_style harmonic
read_data sheet.data
pair_coeff * * 1.0 1.0
pair_modify shift yes
special_bonds lj 0 1 1
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
group top type 2
group free type 1
fix 1 free nve
fix 2 top setforce 0 0 0
fix 3 free gravity 0.5 vector 0 -1 0
fix_modify 3 energy yes
fix 4 free viscous 0.1
fix 5 all enforce2d
timestep 0.002
thermo 1
thermo_style custom step temp press pe ke evdwl ebond
thermo_modify norm yes format float %.17g
run 200
write_dump all custom final.dump id x y z ix iy modify sort id format float %.17g
)";

}  // namespace macromd::testing_lammps
