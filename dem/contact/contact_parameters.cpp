#include "dem/contact/contact_parameters.h"

#include "dem/common_names.h"
#include "dem/contact/restitution.h"

namespace dem {

PairConstantsTable::PairConstantsTable(const MaterialTable &materials, double exponent,
                                       bool needs_springs)
    : n_(materials.size()), table_(static_cast<std::size_t>(n_ * n_)) {
  for (int a = 0; a < n_; ++a)
    for (int b = a; b < n_; ++b) {
      const Material &ma = materials[a], &mb = materials[b];
      const PairProperties &pp = materials.pair(a, b);
      PairConstants c;
      c.E_eff = 1.0 / ((1 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus +
                       (1 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus);
      c.G_eff = 1.0 / ((2 - ma.poisson_ratio) / ma.shear_modulus() + (2 - mb.poisson_ratio) / mb.shear_modulus());
      c.k_n = pp.normal_stiffness;
      c.k_t = pp.tangential_stiffness;
      const std::string who = "pair (" + ma.name + ", " + mb.name + "): ";
      if (needs_springs) {
        require(c.k_n > 0.0, who + "normal stiffness k_n (N/m) of the linear law", c.k_n, "> 0");
        require(c.k_t >= 0.0, who + "tangential stiffness k_t (N/m) of the linear law", c.k_t, ">= 0");
      }
      c.friction = pp.friction;
      c.rolling_friction = pp.rolling_friction;
      c.damping = damping_for_restitution(pp.restitution, exponent, who);
      table_[a * n_ + b] = c;
      table_[b * n_ + a] = c;
    }
}

} // namespace dem
