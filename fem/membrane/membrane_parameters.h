#pragma once
// Parameters of the membrane, one struct per concept.  Each struct declares its own entries
// (with ranges in the patterns and documentation in the declaration) inside the subsection
// named by `section`, parses them back, and validates values set programmatically.
// All together they form the ParameterHandler section "Membrane".
#include <string>

namespace dealii {
class ParameterHandler;
}

namespace fem {

/// The lateral surface of the wedge 0 <= phi <= theta, 0 <= z <= H, theta = 360 deg / n.
struct MeshParameters {
  static constexpr const char *section = "Mesh";
  double radius = 0.0505;          ///< R (m)
  double height = 0.2;             ///< H (m)
  unsigned int n_wedges = 4;       ///< n: the wedge angle is theta = 2 pi / n (n = 1: full sleeve)
  unsigned int cells_around = 8;   ///< n_phi, cells along the arc
  unsigned int cells_along_height = 16; ///< n_z
  double element_size = 0.0;       ///< > 0: overrides the cell counts, h = target edge length (m)
  unsigned int degree = 1;         ///< polynomial degree of FE_Q (1 or 2)

  double wedge_angle() const;      ///< theta (rad)
  unsigned int n_phi() const;      ///< cells along the arc, after element_size is applied
  unsigned int n_z() const;        ///< cells along the height, after element_size is applied
  void validate() const;           ///< throws InputError naming the parameter and its range
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
  /// Element size and Polynomial degree alone, in the current subsection, the element size
  /// documented by `element_size_doc`: the entries of a sleeve whose R, H and n are given
  /// elsewhere (the app's Membrane/Mesh, the specimen's geometry).
  static void declare_element_parameters(dealii::ParameterHandler &prm, const std::string &element_size_doc);
  void parse_element_parameters(dealii::ParameterHandler &prm);
};

enum class MaterialModel {
  tension_field_neo_hookean, ///< neo-Hookean that wrinkles instead of carrying compression
  neo_hookean,               ///< neo-Hookean, also in compression
  st_venant_kirchhoff
};

/// The latex: constitutive model, stiffness, thickness and density.
struct MaterialParameters {
  static constexpr const char *section = "Material";
  MaterialModel model = MaterialModel::tension_field_neo_hookean;
  double youngs_modulus = 1.4e6;   ///< E (Pa); incompressible neo-Hookean (both): mu = E / 3
  double poissons_ratio = 0.49;    ///< nu, St Venant-Kirchhoff only (the neo-Hookean is incompressible)
  double thickness = 0.3e-3;       ///< t0 (m)
  double density = 930.0;          ///< rho (kg/m^3), for the explicit stepper's mass

  double shear_modulus() const;    ///< mu = E / (2 (1 + nu)) with nu = 1/2 for the neo-Hookean
  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// What holds the bottom and top edges of the sleeve.
enum class EdgeCondition {
  sealed,           ///< glued to the platen: u = (0, 0, w), w the platen displacement
  sliding_radially, ///< u_z = w and u_phi = 0, u_r free (the long-tube test)
  free              ///< no constraint
};

struct EdgeParameters {
  static constexpr const char *section = "Edges";
  EdgeCondition bottom = EdgeCondition::sealed;
  EdgeCondition top = EdgeCondition::sealed;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// Quasi-static Newton-Raphson with backtracking line search and load stepping.
struct NewtonParameters {
  static constexpr const char *section = "Newton";
  unsigned int max_iterations = 25;   ///< per load step
  double relative_tolerance = 1e-10;  ///< |r| <= tol |r_0| (r_0: residual at the start of the step)
  double absolute_tolerance = 1e-11;  ///< |r| <= tol (N): a step that starts in equilibrium
  unsigned int load_steps = 1;        ///< the change of loads is applied in this many equal steps
  unsigned int max_line_search_halvings = 20; ///< the tension field needs up to ~16 (see the entry's documentation)

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// Explicit central-difference dynamics with lumped mass and mass-proportional damping.
struct ExplicitParameters {
  static constexpr const char *section = "Explicit dynamics";
  double mass_damping = 0.0;          ///< alpha (1/s) in M a + alpha M v + r(u) = 0
  double safety_factor = 0.8;         ///< dt = safety * dt_critical

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// The ParameterHandler section "Membrane" with the subsections above.
struct MembraneParameters {
  static constexpr const char *section = "Membrane";
  MeshParameters mesh;
  MaterialParameters material;
  EdgeParameters edges;
  NewtonParameters newton;
  ExplicitParameters explicit_dynamics;

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

} // namespace fem
