#pragma once
// Materials and per-material-pair interaction properties.  Particle-particle and
// particle-platen friction differ in the steel-sphere tests, so friction and restitution are
// properties of a *pair* of materials, not of one material.
#include <string>
#include <vector>

namespace dem {

struct Material {
  std::string name;
  double density = 0.0;        ///< kg/m^3, > 0
  double youngs_modulus = 0.0; ///< E (Pa), > 0
  double poisson_ratio = 0.0;  ///< nu, -1 < nu < 0.5

  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// Interaction properties of a pair of materials.
struct PairProperties {
  double friction = 0.0;    ///< Coulomb coefficient mu >= 0
  double restitution = 1.0; ///< normal coefficient of restitution e, 0 < e <= 1
  /// Spring constants (N/m) of the linear spring-dashpot law; unused by Hertz-Mindlin.
  double normal_stiffness = 0.0;
  double tangential_stiffness = 0.0;
  /// Rolling resistance mu_r >= 0 (dimensionless): a torque mu_r R* F_n against the relative
  /// spin (ConstantTorqueRolling, contact_law.h).  0, the default, is none, at no cost.
  double rolling_friction = 0.0;
};

/// The materials of a run and the properties of each (unordered) pair of them.
class MaterialTable {
public:
  /// A table of one material (id 0) interacting with itself (and with walls of it) through `pair`.
  static MaterialTable single(const Material &material, const PairProperties &pair);

  /// Validates and adds a material; returns its id.
  int add(const Material &material);
  /// Sets the properties of the pair (a, b) (and (b, a)); validates the ranges.
  void set_pair(int a, int b, const PairProperties &properties);

  int size() const { return static_cast<int>(materials_.size()); }
  const Material &operator[](int i) const { return materials_.at(i); }
  const PairProperties &pair(int a, int b) const;

private:
  std::vector<Material> materials_;
  std::vector<PairProperties> pairs_; // size()^2, symmetric
};

} // namespace dem
