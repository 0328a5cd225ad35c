#pragma once
// Constants of one material pair, derived once from the MaterialTable for the contact law in
// use, so that the per-contact code only reads them.
#include "dem/particles/material.h"

#include <vector>

namespace dem {

struct PairConstants {
  double E_eff = 0.0;   ///< E*, 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 (Pa)      [Hertz]
  double G_eff = 0.0;   ///< G*, 1/G* = (2-nu1)/G1 + (2-nu2)/G2 (Pa)          [Mindlin]
  double k_n = 0.0;     ///< normal spring (N/m)                                [linear]
  double k_t = 0.0;     ///< tangential spring (N/m)                            [linear]
  double friction = 0.0;
  double rolling_friction = 0.0; ///< mu_r of the rolling resistance (dimensionless); 0 = none
  double damping = 0.0; ///< eta in F_d = -eta sqrt(m* S_n) v_n (dimensionless)
};

/// Pair constants for every ordered material pair, laid out as a dense n x n table.
class PairConstantsTable {
public:
  PairConstantsTable() = default;
  /// `normal_exponent` is p of the normal law F ~ delta^p, needed to calibrate the damping.
  PairConstantsTable(const MaterialTable &materials, double normal_exponent, bool needs_springs);

  const PairConstants &operator()(int a, int b) const { return table_[a * n_ + b]; }
  /// Changes the friction of the pair (a, b) and (b, a); the other constants stay.
  void set_friction(int a, int b, double mu) { table_[a * n_ + b].friction = table_[b * n_ + a].friction = mu; }
  int size() const { return n_; }

private:
  int n_ = 0;
  std::vector<PairConstants> table_;
};

} // namespace dem
