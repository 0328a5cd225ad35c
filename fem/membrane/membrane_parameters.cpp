#include "fem/membrane/membrane_parameters.h"

#include "fem/membrane/fem_error.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <limits>

namespace fem {

using dealii::ParameterHandler;
namespace Patterns = dealii::Patterns;

namespace {
constexpr double pi = 3.14159265358979323846;
const double max_double = std::numeric_limits<double>::max();

// A cell must span less than a half turn for its chart (r, phi, z) to be unwrapped without
// ambiguity; at most a quarter turn keeps the curved geometry well resolved: ceil(4 / n) cells.
unsigned int minimum_cells_around(unsigned int n_wedges) { return (4 + n_wedges - 1) / n_wedges; }

std::string edge_name(EdgeCondition c) {
  switch (c) {
  case EdgeCondition::sealed:
    return "sealed";
  case EdgeCondition::sliding_radially:
    return "sliding radially";
  case EdgeCondition::free:
    return "free";
  }
  return "sealed";
}

// The Model keywords, in the order of the selection (the first is the default).
struct ModelName {
  MaterialModel model;
  const char *keyword;
};
constexpr ModelName model_names[] = {{MaterialModel::tension_field_neo_hookean, "neo-Hookean tension field"},
                                     {MaterialModel::neo_hookean, "neo-Hookean"},
                                     {MaterialModel::st_venant_kirchhoff, "St Venant-Kirchhoff"}};

std::string model_selection() {
  std::string s;
  for (const ModelName &n : model_names)
    s += (s.empty() ? "" : "|") + std::string(n.keyword);
  return s;
}

MaterialModel model_from_name(const std::string &s) {
  for (const ModelName &n : model_names)
    if (s == n.keyword)
      return n.model;
  throw InputError("Membrane/Material/Model '" + s + "' is unknown: must be " + model_selection());
}

EdgeCondition edge_from_name(const std::string &s) {
  if (s == "sliding radially")
    return EdgeCondition::sliding_radially;
  if (s == "free")
    return EdgeCondition::free;
  if (s == "sealed")
    return EdgeCondition::sealed;
  throw InputError("edge condition '" + s + "' is unknown: must be sealed|sliding radially|free");
}
} // namespace

// ---------------------------------------------------------------------------------- Mesh
double MeshParameters::wedge_angle() const { return 2.0 * pi / n_wedges; }

unsigned int MeshParameters::n_phi() const {
  if (element_size <= 0.0)
    return cells_around;
  const auto n = static_cast<unsigned int>(std::ceil(radius * wedge_angle() / element_size - 1e-9));
  return std::max(n, minimum_cells_around(n_wedges));
}

unsigned int MeshParameters::n_z() const {
  if (element_size <= 0.0)
    return cells_along_height;
  return std::max(1u, static_cast<unsigned int>(std::ceil(height / element_size - 1e-9)));
}

void MeshParameters::validate() const {
  require(radius > 0.0, "Membrane/Mesh/Radius", radius, "> 0 (m)");
  require(height > 0.0, "Membrane/Mesh/Height", height, "> 0 (m)");
  require(n_wedges >= 1 && n_wedges <= 360, "Membrane/Mesh/Number of wedges", n_wedges, "in [1, 360]");
  require(element_size >= 0.0, "Membrane/Mesh/Element size", element_size, ">= 0 (m; 0 = use the cell counts)");
  require(degree >= 1 && degree <= 2, "Membrane/Mesh/Polynomial degree", degree, "1 or 2");
  const unsigned int minimum = minimum_cells_around(n_wedges);
  require(n_phi() >= minimum, "Membrane/Mesh/Cells around", n_phi(),
          ">= " + std::to_string(minimum) + " for this wedge angle (each cell spans at most 90 degrees)");
  require(n_z() >= 1, "Membrane/Mesh/Cells along height", n_z(), ">= 1");
}

void MeshParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Radius", "0.0505", Patterns::Double(0, max_double), "Reference radius R of the sleeve (m).");
  prm.declare_entry("Height", "0.2", Patterns::Double(0, max_double), "Reference height H of the sleeve (m).");
  prm.declare_entry("Number of wedges", "4", Patterns::Integer(1, 360),
                    "n: the wedge angle is theta = 360/n degrees; 1 is the closed sleeve.");
  prm.declare_entry("Cells around", "8", Patterns::Integer(1),
                    "Cells along the arc of the wedge (each spans at most 90 degrees).");
  prm.declare_entry("Cells along height", "16", Patterns::Integer(1), "Cells along the height.");
  declare_element_parameters(prm, "Target cell edge length (m); 0 uses the cell counts above, > 0 overrides them.");
  prm.leave_subsection();
}

void MeshParameters::declare_element_parameters(ParameterHandler &prm, const std::string &element_size_doc) {
  prm.declare_entry("Element size", "0", Patterns::Double(0, max_double), element_size_doc);
  prm.declare_entry("Polynomial degree", "1", Patterns::Integer(1, 2), "Degree of the FE_Q elements (1 or 2).");
}

void MeshParameters::parse_element_parameters(ParameterHandler &prm) {
  element_size = prm.get_double("Element size");
  degree = static_cast<unsigned int>(prm.get_integer("Polynomial degree"));
}

void MeshParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  radius = prm.get_double("Radius");
  height = prm.get_double("Height");
  n_wedges = static_cast<unsigned int>(prm.get_integer("Number of wedges"));
  cells_around = static_cast<unsigned int>(prm.get_integer("Cells around"));
  cells_along_height = static_cast<unsigned int>(prm.get_integer("Cells along height"));
  parse_element_parameters(prm);
  prm.leave_subsection();
}

// ------------------------------------------------------------------------------ Material
double MaterialParameters::shear_modulus() const {
  const double nu = model == MaterialModel::st_venant_kirchhoff ? poissons_ratio : 0.5;
  return youngs_modulus / (2.0 * (1.0 + nu));
}

void MaterialParameters::validate() const {
  require(youngs_modulus > 0.0, "Membrane/Material/Young's modulus", youngs_modulus, "> 0 (Pa)");
  require(thickness > 0.0, "Membrane/Material/Thickness", thickness, "> 0 (m)");
  require(density > 0.0, "Membrane/Material/Density", density, "> 0 (kg/m^3)");
  if (model == MaterialModel::st_venant_kirchhoff)
    require(poissons_ratio >= 0.0 && poissons_ratio < 1.0, "Membrane/Material/Poisson's ratio", poissons_ratio,
            "in [0, 1) (plane stress)");
}

void MaterialParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Model", model_names[0].keyword, Patterns::Selection(model_selection()),
                    "neo-Hookean tension field: the incompressible neo-Hookean membrane "
                    "(W = mu/2 (l1^2 + l2^2 + l1^-2 l2^-2 - 3), mu = E/3) that wrinkles instead of "
                    "carrying compression (relaxed energy: uniaxial tension along l1 where "
                    "l2 < l1^-1/2, stress free where l1 <= 1; regularised as documented in "
                    "fem/material/tension_field_neo_hookean.h); neo-Hookean: the same membrane, also in compression; "
                    "St Venant-Kirchhoff: plane stress, S = lambda' tr(E) I + 2 mu E.");
  prm.declare_entry("Young's modulus", "1.4e6", Patterns::Double(0, max_double), "E of the latex (Pa).");
  prm.declare_entry("Poisson's ratio", "0.49", Patterns::Double(0, 1),
                    "nu, St Venant-Kirchhoff only: the neo-Hookean membrane is incompressible.");
  prm.declare_entry("Thickness", "0.3e-3", Patterns::Double(0, max_double), "Reference thickness t0 (m).");
  prm.declare_entry("Density", "930", Patterns::Double(0, max_double),
                    "Mass density (kg/m^3), used by the explicit dynamic stepper only.");
  prm.leave_subsection();
}

void MaterialParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  model = model_from_name(prm.get("Model"));
  youngs_modulus = prm.get_double("Young's modulus");
  poissons_ratio = prm.get_double("Poisson's ratio");
  thickness = prm.get_double("Thickness");
  density = prm.get_double("Density");
  prm.leave_subsection();
}

// --------------------------------------------------------------------------------- Edges
void EdgeParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  const auto pattern = Patterns::Selection("sealed|sliding radially|free");
  const std::string doc = ": sealed = glued to the platen (u = (0, 0, w), w the platen displacement); "
                          "sliding radially = u_z = w and u_phi = 0; free = unconstrained.";
  prm.declare_entry("Bottom", edge_name(EdgeCondition::sealed), pattern, "Bottom edge" + doc);
  prm.declare_entry("Top", edge_name(EdgeCondition::sealed), pattern, "Top edge" + doc);
  prm.leave_subsection();
}

void EdgeParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  bottom = edge_from_name(prm.get("Bottom"));
  top = edge_from_name(prm.get("Top"));
  prm.leave_subsection();
}

// -------------------------------------------------------------------------------- Newton
void NewtonParameters::validate() const {
  require(max_iterations >= 1, "Membrane/Newton/Maximum iterations", max_iterations, ">= 1");
  require(relative_tolerance > 0.0 && relative_tolerance < 1.0, "Membrane/Newton/Relative tolerance",
          relative_tolerance, "in (0, 1)");
  require(absolute_tolerance > 0.0, "Membrane/Newton/Absolute tolerance", absolute_tolerance, "> 0 (N)");
  require(load_steps >= 1, "Membrane/Newton/Load steps", load_steps, ">= 1");
  require(max_line_search_halvings <= 30, "Membrane/Newton/Maximum line search halvings", max_line_search_halvings,
          "in [0, 30]");
}

void NewtonParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Maximum iterations", "25", Patterns::Integer(1),
                    "Newton iterations per load step; reaching it is an error, never 'converged'.");
  prm.declare_entry("Relative tolerance", "1e-10", Patterns::Double(0, 1),
                    "Converged when |r| <= tol |r_0|, r_0 the residual at the start of the load step.");
  prm.declare_entry("Absolute tolerance", "1e-11", Patterns::Double(0, max_double),
                    "Converged when |r| <= tol (N), whatever r_0.");
  prm.declare_entry("Load steps", "1", Patterns::Integer(1),
                    "Number of equal increments in which a change of loads is applied.");
  prm.declare_entry("Maximum line search halvings", "20", Patterns::Integer(0, 30),
                    "Backtracking halves the Newton step until |r| decreases (Armijo, c = 1e-4).  A "
                    "wrinkled point keeps only the fraction eps = 1e-3 of its stiffness across the wrinkles "
                    "(fem/material/tension_field_neo_hookean.h): a step that turns it taut overshoots by up to "
                    "1/eps ~ 2^10, and a shortened wrinkling sleeve needed up to 16 halvings.  A halving "
                    "costs one residual assembly; a step that fails them all is a ConvergenceError.");
  prm.leave_subsection();
}

void NewtonParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  max_iterations = static_cast<unsigned int>(prm.get_integer("Maximum iterations"));
  relative_tolerance = prm.get_double("Relative tolerance");
  absolute_tolerance = prm.get_double("Absolute tolerance");
  load_steps = static_cast<unsigned int>(prm.get_integer("Load steps"));
  max_line_search_halvings = static_cast<unsigned int>(prm.get_integer("Maximum line search halvings"));
  prm.leave_subsection();
}

// ----------------------------------------------------------------------------- Explicit
void ExplicitParameters::validate() const {
  require(mass_damping >= 0.0, "Membrane/Explicit dynamics/Mass damping", mass_damping, ">= 0 (1/s)");
  require(safety_factor > 0.0 && safety_factor <= 1.0, "Membrane/Explicit dynamics/Time step safety factor",
          safety_factor, "in (0, 1]");
}

void ExplicitParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Mass damping", "0", Patterns::Double(0, max_double),
                    "alpha (1/s) of the mass-proportional damping force -alpha M v.");
  prm.declare_entry("Time step safety factor", "0.8", Patterns::Double(0, 1),
                    "The time step is this fraction of the critical step 2/omega_max (damped).");
  prm.leave_subsection();
}

void ExplicitParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  mass_damping = prm.get_double("Mass damping");
  safety_factor = prm.get_double("Time step safety factor");
  prm.leave_subsection();
}

// ----------------------------------------------------------------------------- Membrane
void MembraneParameters::validate() const {
  mesh.validate();
  material.validate();
  newton.validate();
  explicit_dynamics.validate();
}

void MembraneParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  MeshParameters::declare_parameters(prm);
  MaterialParameters::declare_parameters(prm);
  EdgeParameters::declare_parameters(prm);
  NewtonParameters::declare_parameters(prm);
  ExplicitParameters::declare_parameters(prm);
  prm.leave_subsection();
}

void MembraneParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  mesh.parse_parameters(prm);
  material.parse_parameters(prm);
  edges.parse_parameters(prm);
  newton.parse_parameters(prm);
  explicit_dynamics.parse_parameters(prm);
  prm.leave_subsection();
  validate();
}

} // namespace fem
