#include "dem/particles/material.h"

#include "dem/contact/restitution.h"

#include "dem/common_names.h"

#include <cmath>

namespace dem {

MaterialTable MaterialTable::single(const Material &material, const PairProperties &pair) {
  MaterialTable t;
  const int a = t.add(material);
  t.set_pair(a, a, pair);
  return t;
}

int MaterialTable::add(const Material &m) {
  const std::string who = "material '" + m.name + "': ";
  require(m.density > 0.0 && std::isfinite(m.density), who + "density (kg/m^3)", m.density, "> 0");
  require(m.youngs_modulus > 0.0 && std::isfinite(m.youngs_modulus), who + "Young's modulus E (Pa)",
          m.youngs_modulus, "> 0");
  require(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5, who + "Poisson's ratio nu", m.poisson_ratio,
          "in (-1, 0.5)");
  const int n = size();
  std::vector<PairProperties> grown(static_cast<std::size_t>((n + 1) * (n + 1)));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      grown[a * (n + 1) + b] = pairs_[a * n + b];
  pairs_.swap(grown);
  materials_.push_back(m);
  return n;
}

void MaterialTable::set_pair(int a, int b, const PairProperties &p) {
  const int n = size();
  require(a >= 0 && a < n, "material id", a, "in [0, " + std::to_string(n - 1) + "]");
  require(b >= 0 && b < n, "material id", b, "in [0, " + std::to_string(n - 1) + "]");
  const std::string who = "pair (" + materials_[a].name + ", " + materials_[b].name + "): ";
  require(p.friction >= 0.0 && std::isfinite(p.friction), who + "friction coefficient mu", p.friction,
          ">= 0");
  require(p.restitution >= min_restitution && p.restitution <= 1.0, who + "coefficient of restitution e",
          p.restitution, std::string("in ") + restitution_range + " (calibrated viscous damping)");
  require(p.rolling_friction >= 0.0 && std::isfinite(p.rolling_friction), who + "rolling friction coefficient mu_r",
          p.rolling_friction, ">= 0");
  require(p.normal_stiffness >= 0.0, who + "normal stiffness k_n (N/m)", p.normal_stiffness, ">= 0");
  require(p.tangential_stiffness >= 0.0, who + "tangential stiffness k_t (N/m)", p.tangential_stiffness,
          ">= 0");
  pairs_[a * n + b] = p;
  pairs_[b * n + a] = p;
}

const PairProperties &MaterialTable::pair(int a, int b) const { return pairs_.at(a * size() + b); }

} // namespace dem
