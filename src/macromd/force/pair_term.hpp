#pragma once
// What a pair potential returns for one pair at squared distance r^2.

namespace macromd {

struct PairTerm {
  double force_over_r;  // F(r) / r, positive when repulsive; force on i is F/r * (r_i - r_j)
  double energy;        // E(r)
};

}  // namespace macromd
