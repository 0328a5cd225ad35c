#include "triaxial_parameters.h"

#include "entry_checks.h"
#include "entry_error.h"
#include "packing_file.h"
#include "parameter_file.h"
#include "specimen_capacity.h"

#include "common/error.h"
#include "dem/contact/contact_models.h"
#include "dem/packing/size_distribution.h"
#include "triaxial/loading/program_types.h"

#include <deal.II/base/parameter_handler.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>

namespace app {

using common::InputError;
using dealii::ParameterHandler;
namespace Patterns = dealii::Patterns;

namespace {
constexpr double pi = 3.14159265358979323846;
const double max_double = std::numeric_limits<double>::max();

std::vector<double> doubles(const std::string &list) {
  std::vector<double> out;
  for (const std::string &s : dealii::Utilities::split_string_list(list))
    out.push_back(std::stod(s));
  return out;
}

/// A default as a user writes it: the shortest %g that reads back as the same double (0.15,
/// not 0.14999999999999999), so that print-parameters and parameters.prm lose nothing.
std::string number(double x) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x)
      break;
  }
  return text;
}

/// A loading program's entries on the ParameterHandler, inside Loading/<subsection>.
class HandlerEntries : public triaxial::ProgramEntries {
public:
  HandlerEntries(ParameterHandler &prm, std::string subsection)
      : prm_(prm), subsection_(std::move(subsection)) {}
  std::string entry_name(const std::string &entry) const override {
    return std::string(LoadingParameters::section) + "/" + subsection_ + "/" + entry;
  }
  void declare_double(const std::string &entry, double value, double low, double high,
                      const std::string &doc) override {
    prm_.declare_entry(entry, number(value), Patterns::Double(low, high), doc);
  }
  void declare_doubles(const std::string &entry, const std::string &value, double low, double high,
                       const std::string &doc) override {
    prm_.declare_entry(entry, value, Patterns::List(Patterns::Double(low, high), 1), doc);
  }
  void declare_integer(const std::string &entry, long value, long low, long high,
                       const std::string &doc) override {
    prm_.declare_entry(entry, std::to_string(value),
                       Patterns::Integer(static_cast<int>(low), static_cast<int>(high)), doc);
  }
  void declare_selection(const std::string &entry, const std::string &value, const std::string &options,
                         const std::string &doc) override {
    prm_.declare_entry(entry, value, Patterns::Selection(options), doc);
  }
  double get_double(const std::string &entry) const override { return prm_.get_double(entry); }
  std::vector<double> get_doubles(const std::string &entry) const override {
    return doubles(prm_.get(entry));
  }
  long get_integer(const std::string &entry) const override { return prm_.get_integer(entry); }
  std::string get(const std::string &entry) const override { return prm_.get(entry); }

private:
  ParameterHandler &prm_;
  std::string subsection_;
};
} // namespace

// ------------------------------------------------------------------------------ Geometry
unsigned int GeometryParameters::n_sectors() const {
  return wedge_angle_deg > 0.0 ? static_cast<unsigned int>(std::lround(360.0 / wedge_angle_deg)) : sectors;
}

double GeometryParameters::wedge_angle() const { return 2.0 * pi / n_sectors(); }

void GeometryParameters::validate() const {
  if (wedge_angle_deg > 0.0)
    require_entry(std::abs(360.0 / wedge_angle_deg - n_sectors()) < 1e-9 * n_sectors(),
                  "Geometry/Wedge angle", wedge_angle_deg,
                  "0 or 360/n degrees for an integer n (the wedge must tile the cylinder)");
}

void GeometryParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Radius", "0.0505", Patterns::Double(0, max_double), "Specimen radius R (m), > 0.");
  prm.declare_entry("Height", "0.1", Patterns::Double(0, max_double),
                    "Initial specimen height H (m), > 0, the distance between the platens.");
  prm.declare_entry(
      "Number of sectors", "4", Patterns::Integer(1, 360),
      "n: the simulated wedge is 0 <= phi <= 360/n degrees, periodic in phi; 1 is the full cylinder.  "
      "Set this or Wedge angle: both set are refused unless Wedge angle is 0 or 360/n.  A sphere of radius r "
      "clear of its own periodic images needs R >= r (1 + 1/sin(180/n degrees)).");
  prm.declare_entry("Wedge angle", "0", Patterns::Double(0, 360),
                    "theta (degrees); 0 uses the number of sectors, otherwise it replaces it and 360/theta "
                    "must be an integer.  Set this or Number of sectors (both set: they must agree).");
  prm.leave_subsection();
}

void GeometryParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  radius = prm.get_double("Radius");
  height = prm.get_double("Height");
  sectors = static_cast<unsigned int>(prm.get_integer("Number of sectors"));
  wedge_angle_deg = prm.get_double("Wedge angle");
  prm.leave_subsection();
}

// ----------------------------------------------------------------------------- Particles
void ParticleParameters::validate() const {
  require_entry(poisson_ratio > -1.0 && poisson_ratio < 0.5, "Particles/Poisson's ratio", poisson_ratio,
                "in (-1, 0.5)");
  if (size_kind == SizeKind::uniform) {
    require_entry(max_diameter >= min_diameter, "Particles/Maximum diameter", max_diameter,
                  ">= Particles/Minimum diameter = " + std::to_string(min_diameter) + " (m)");
  } else {
    require_entry(fractions.size() == diameters.size(), "Particles/Fractions",
                  static_cast<double>(fractions.size()),
                  "equal to the number of Particles/Diameters (" + std::to_string(diameters.size()) + ")",
                  "Particles/Fractions: number of values");
    double sum = 0.0;
    for (const double f : fractions)
      sum += f;
    require_entry(std::abs(sum - 1.0) <= 1e-9, "Particles/Fractions", sum, "1 (within 1e-9)",
                  "Particles/Fractions: sum");
  }
  if (source == PackingSource::lattice)
    require_entry(size_kind == SizeKind::classes && diameters.size() == 1, "Particles/Diameters",
                  static_cast<double>(diameters.size()),
                  "1 for Source = lattice (an FCC lattice of equal spheres)",
                  "Particles/Diameters: number of classes");
  if (source == PackingSource::file && file.empty())
    throw EntryError("Particles/File", "Particles/File is empty: Source = file needs a .csv or .h5 packing");
}

void ParticleParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Density", "7800", Patterns::Double(0, max_double),
                    "Particle density rho (kg/m^3), > 0.");
  prm.declare_entry("Young's modulus", "210e9", Patterns::Double(0, max_double), "Particle E (Pa), > 0.");
  prm.declare_entry("Poisson's ratio", "0.28", Patterns::Double(-1, 0.5), "Particle nu, in (-1, 0.5).");
  prm.declare_entry("Size distribution", "classes", Patterns::Selection("classes|uniform"),
                    "classes: Diameters with Fractions; uniform: diameters uniform by number in "
                    "[Minimum diameter, Maximum diameter].");
  prm.declare_entry("Diameters", "5e-3", Patterns::List(Patterns::Double(0, max_double), 1),
                    "Class diameters (m), each > 0, comma separated.");
  prm.declare_entry("Fractions", "1", Patterns::List(Patterns::Double(0, 1), 1),
                    "Fraction of each class (summing to 1), by Fraction basis.");
  prm.declare_entry("Fraction basis", "number", Patterns::Selection("number|mass"),
                    "Whether Fractions count particles or mass (equal densities: n_k ~ w_k / d_k^3).");
  prm.declare_entry("Minimum diameter", "4e-3", Patterns::Double(0, max_double),
                    "Uniform range: d_min (m), > 0.");
  prm.declare_entry("Maximum diameter", "6e-3", Patterns::Double(0, max_double),
                    "Uniform range: d_max (m), >= d_min.");
  prm.declare_entry("Source", "generation", Patterns::Selection("generation|lattice|file"),
                    "generation: a seeded random packing at Porosity (Numerics/Seed); lattice: FCC with "
                    "the cube axis vertical and a site on the axis (one diameter class; the spheres that "
                    "would overlap their own periodic images near the axis are left out); file: File.");
  prm.declare_entry("Porosity", "0.42", Patterns::Double(0.26, 1),
                    "Target porosity of a generated packing, 1 - solid volume / (theta/2 R^2 H); a loose "
                    "value (0.42-0.45) is densified by the consolidation.");
  prm.declare_entry("File", "", Patterns::Anything(),
                    "Initial packing for Source = file: .csv (x,y,z,r[,vx,vy,vz,wx,wy,wz]) or .h5 "
                    "(positions, radii[, velocities, spins]); every sphere inside the wedge specimen.");
  prm.leave_subsection();
}

void ParticleParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  density = prm.get_double("Density");
  youngs_modulus = prm.get_double("Young's modulus");
  poisson_ratio = prm.get_double("Poisson's ratio");
  size_kind = prm.get("Size distribution") == "uniform" ? SizeKind::uniform : SizeKind::classes;
  diameters = doubles(prm.get("Diameters"));
  fractions = doubles(prm.get("Fractions"));
  basis = prm.get("Fraction basis") == "mass" ? FractionBasis::mass : FractionBasis::number;
  min_diameter = prm.get_double("Minimum diameter");
  max_diameter = prm.get_double("Maximum diameter");
  const std::string s = prm.get("Source");
  source = s == "lattice" ? PackingSource::lattice
           : s == "file"  ? PackingSource::file
                          : PackingSource::generation;
  porosity = prm.get_double("Porosity");
  file = prm.get("File");
  prm.leave_subsection();
}

// --------------------------------------------------------------------------- Contact law
void ContactLawParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  // Keywords, default and documentation come from the models' registry (dem/contact/contact_models.h).
  prm.declare_entry("Model", dem::contact_model_keyword(ContactLawParameters().model),
                    Patterns::Selection(dem::contact_model_keywords("|")),
                    dem::contact_model_documentation() + ".  Serves every contact.");
  prm.declare_entry("Friction", "0.096", Patterns::Double(0, max_double),
                    "Particle-particle Coulomb coefficient mu (|F_t| <= mu F_n).");
  prm.declare_entry("Restitution", "0.5", Patterns::Double(0, 1),
                    "Normal coefficient of restitution e in (0, 1] (viscous normal damping), every contact.");
  prm.declare_entry("Normal stiffness", "1e6", Patterns::Double(0, max_double),
                    "Linear model: k_n (N/m), > 0.");
  prm.declare_entry("Tangential stiffness", "0.8e6", Patterns::Double(0, max_double),
                    "Linear model: k_t (N/m), > 0.");
  prm.declare_entry("Rolling friction", "0", Patterns::Double(0, max_double),
                    "Particle-particle rolling resistance mu_r >= 0 (dimensionless): a torque "
                    "mu_r R* F_n against the relative spin of the two spheres (constant directional "
                    "torque, Ai et al. 2011 model A), at most what stops that spin within the step; "
                    "0 = none, at no cost.  Particle-wall contacts have none.");
  prm.leave_subsection();
}

void ContactLawParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  model = dem::contact_model_from_keyword(prm.get("Model"));
  friction = prm.get_double("Friction");
  restitution = prm.get_double("Restitution");
  normal_stiffness = prm.get_double("Normal stiffness");
  tangential_stiffness = prm.get_double("Tangential stiffness");
  rolling_friction = prm.get_double("Rolling friction");
  prm.leave_subsection();
}

// ---------------------------------------------------------------------- Lateral boundary
void LateralBoundaryParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry(
      "Type", "membrane", Patterns::Selection("membrane|rigid cylinder|fixed cylinder"),
      "membrane: the latex membrane of section Membrane under the vacuum sigma_3 (a follower "
      "pressure), coupled to the particles as section Coupling says; the specimen is prepared in a "
      "rigid mould of radius R, which is then taken off.  rigid cylinder: a rigid cylinder rho = R "
      "holding the radial stress sigma_3 (a stress servo).  fixed cylinder: rho = R throughout "
      "(only the axial stress reaches sigma_3).");
  prm.declare_entry("Friction", "0", Patterns::Double(0, max_double),
                    "Particle-cylinder Coulomb coefficient of the rigid cylinders (the membrane's is "
                    "Membrane/Contact/Friction).");
  prm.leave_subsection();
}

void LateralBoundaryParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  const std::string t = prm.get("Type");
  type = t == "membrane"         ? LateralKind::membrane
         : t == "rigid cylinder" ? LateralKind::rigid_cylinder
                                 : LateralKind::fixed_cylinder;
  friction = prm.get_double("Friction");
  prm.leave_subsection();
}

// ------------------------------------------------------------------------------ Membrane
void MembraneSectionParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  fem::MaterialParameters::declare_parameters(prm);
  prm.enter_subsection(fem::MeshParameters::section);
  fem::MeshParameters::declare_element_parameters(
      prm, "Target edge length of the membrane's cells (m); 0 = twice the largest particle diameter, "
           "else at least 1.5 times it (of the generated sizes or of the packing file's spheres: finer "
           "cells have shapes between the contacts that no particle holds).  "
           "The sleeve is the wedge's lateral surface R x H (Geometry), its edges sealed to the platens.");
  prm.leave_subsection();
  prm.enter_subsection("Contact");
  prm.declare_entry("Friction", "0.3", Patterns::Double(0, max_double),
                    "Particle-membrane Coulomb coefficient (latex on steel).");
  prm.declare_entry(
      "Contact modulus", "2e9", Patterns::Double(0, max_double),
      "Young's modulus (Pa) of the membrane in the particles' contact law (Hertz-Mindlin or the "
      "linear law's stiffnesses of Contact law), a penalty: the latex itself is far softer, its "
      "indentation by a sphere is the FE membrane's, at the scale of its cells.  2e9 keeps the "
      "deepest overlap at sigma_3 = 80 kPa below 1% of r (0.3% on average) for steel balls; the "
      "results do not depend on it (README: penalty stiffness).");
  prm.leave_subsection();
  fem::NewtonParameters::declare_parameters(prm);
  fem::ExplicitParameters::declare_parameters(prm);
  prm.leave_subsection();
}

void MembraneSectionParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  material.parse_parameters(prm);
  prm.enter_subsection(fem::MeshParameters::section);
  mesh.parse_element_parameters(prm);
  prm.leave_subsection();
  prm.enter_subsection("Contact");
  friction = prm.get_double("Friction");
  contact_modulus = prm.get_double("Contact modulus");
  prm.leave_subsection();
  newton.parse_parameters(prm);
  explicit_dynamics.parse_parameters(prm);
  prm.leave_subsection();
}

void MembraneSectionParameters::validate() const {
  require_entry(contact_modulus > 0.0, "Membrane/Contact/Contact modulus", contact_modulus, "> 0 (Pa)");
  // fem's checks name their entries "Membrane/Subsection/Entry": the origin is found from it.
  try {
    material.validate();
    newton.validate();
    explicit_dynamics.validate();
  } catch (const common::InputError &e) {
    const std::string what = e.what();
    throw EntryError(what.substr(0, what.find(" = ")), what);
  }
}

fem::MembraneParameters MembraneSectionParameters::fem_parameters(double R, double H, unsigned int n,
                                                                  double element) const {
  fem::MembraneParameters p;
  p.mesh = mesh;
  p.mesh.radius = R;
  p.mesh.height = H;
  p.mesh.n_wedges = n;
  p.mesh.element_size = element;
  p.material = material;
  p.newton = newton;
  p.explicit_dynamics = explicit_dynamics;
  return p;
}

// ------------------------------------------------------------------------------ Coupling
void CouplingSectionParameters::declare_parameters(ParameterHandler &prm) {
  const coupling::CouplingParameters d;
  prm.enter_subsection(section);
  prm.declare_entry(
      "Scheme", "stabilised", Patterns::Selection("stabilised|explicit"),
      "stabilised: the membrane quasi-static, solved by Newton at each exchange with the contacts "
      "linearised in its tangent (stable at any interval).  explicit: the membrane an explicit "
      "dynamic body sub-cycled under the lagged contact loads (unstable once the interval exceeds "
      "about 1/omega of a node on its contacts; for comparison).");
  prm.declare_entry(
      "Interval", std::to_string(d.interval), Patterns::Integer(0),
      "DEM steps between exchanges of loads and geometry; 0 = automatic: a twentieth of the period "
      "2 pi sqrt(m/k) of the lightest particle on the stiffest membrane contact, capped by the "
      "scheme's stable interval.");
  prm.declare_entry(
      "Contact hold", std::to_string(d.contact_hold), Patterns::Integer(0),
      "DEM steps the particle-membrane contacts' forces are held between their evaluations (the "
      "particles' own contacts are evaluated every step); 0 = automatic: a sixtieth of the period "
      "2 pi sqrt(m/k) above, and at most zeta T / (2 pi) (zeta the contacts' least damping ratio: a held "
      "force lags by half the hold), never more than the interval; 1 = every step.");
  prm.declare_entry(
      "Resolve tolerance", number(d.resolve_tolerance), Patterns::Double(0, 1),
      "The stabilised scheme keeps the membrane as it is while it balances its new loads to this "
      "(out-of-balance nodal force over the largest nodal load) and the platens did not move.");
  prm.declare_entry(
      "Maximum motion fraction", number(d.max_motion_fraction), Patterns::Double(0, max_double),
      "The run stops (exit 3) when the membrane moves in one interval by more than this fraction "
      "of the largest contact overlap, five exchanges in a row: the contacts cannot follow it, the "
      "interval is too long.");
  prm.declare_entry(
      "Membrane speed limit", number(d.approach_speed), Patterns::Double(0, max_double),
      "The fastest a membrane node moves towards or away from the axis (m/s): an exchange that would "
      "move it farther in one interval is scaled back (as the servo walls' Loading/Servo speed).  "
      "Along the axis the membrane follows the platens.");
  prm.declare_entry(
      "Axial pre-stretch", number(d.axial_prestretch), Patterns::Double(1, 2),
      "The membrane is mounted stretched axially by this factor (its stress-free length is the "
      "specimen's height over it); 1 = mounted slack-free.  Its tension adds a hoop confinement of "
      "about mu t (1 - lambda^-2) / R (0.7 kPa for the default latex, 1.15 and R = 50 mm).");
  prm.declare_entry("Measured height fraction", number(d.measured_height_fraction), Patterns::Double(0, 1),
                    "sigma_radial and the band's Love-Weber stresses (history lw_*_band) are measured on the "
                    "membrane's cells whose centres lie within this fraction of the height about mid-height "
                    "(at least the middle row): away from the platens, whose sealed edges carry part of the "
                    "vacuum.  1: the whole membrane.");
  prm.leave_subsection();
}

void CouplingSectionParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  values.scheme = prm.get("Scheme") == "explicit" ? coupling::SchemeKind::explicit_dynamic
                                                  : coupling::SchemeKind::stabilised;
  values.interval = static_cast<unsigned int>(prm.get_integer("Interval"));
  values.contact_hold = static_cast<unsigned int>(prm.get_integer("Contact hold"));
  values.resolve_tolerance = prm.get_double("Resolve tolerance");
  values.max_motion_fraction = prm.get_double("Maximum motion fraction");
  values.approach_speed = prm.get_double("Membrane speed limit");
  values.axial_prestretch = prm.get_double("Axial pre-stretch");
  values.measured_height_fraction = prm.get_double("Measured height fraction");
  prm.leave_subsection();
}

// ------------------------------------------------------------------------------- Platens
void PlatenParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Friction", "0.228", Patterns::Double(0, max_double),
                    "Particle-platen Coulomb coefficient (both platens).");
  prm.leave_subsection();
}

void PlatenParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  friction = prm.get_double("Friction");
  prm.leave_subsection();
}

// --------------------------------------------------------------------------- Preparation
void PreparationParameters::validate() const {
  if (method == PreparationMethod::compaction && target_porosity > 0.0)
    require_entry(target_porosity >= 0.26, "Preparation/Target porosity", target_porosity,
                  "0 (the densest state) or in [0.26, 1) (0.26: the densest packing of equal spheres)");
}

void PreparationParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry(
      "Method", "none", Patterns::Selection("none|compaction"),
      "none: the packing is consolidated as it is. compaction: it is first densified in the "
      "mould (lateral wall fixed at Geometry/Radius, bottom platen fixed, top platen a stress servo "
      "at Stress) with Friction on every contact, until the porosity reaches Target porosity or "
      "the packing comes to rest; then the test frictions are restored with the tangential "
      "histories cleared, and the consolidation follows.  With a target porosity a generated "
      "packing is made in a mould taller by (1 - target) / (1 - Particles/Porosity), so that the "
      "prepared specimen is Geometry/Height high.");
  prm.declare_entry(
      "Friction", "0", Patterns::Double(0, max_double),
      "Coulomb coefficient of every contact while compacting: 0 gives the densest state (porosity "
      "~0.39 for equal spheres in a cylinder 20 diameters wide), larger values looser ones.");
  prm.declare_entry(
      "Target porosity", "0", Patterns::Double(0, 1),
      "Compaction stops when the porosity 1 - solid volume / (theta/2 R^2 H) reaches it, or when "
      "the packing is at rest (for three Loading/Consolidation windows in a row the platen stress "
      "within Loading/Consolidation tolerance of Stress and the porosity changing by less than "
      "Porosity tolerance); 0: at rest, the densest state of Friction.  A target that the packing comes to "
      "rest above is an error.  The compaction moves the platen at most at Loading/Servo speed.");
  prm.declare_entry(
      "Porosity tolerance", "1e-4", Patterns::Double(0, 1),
      "At rest (see Target porosity) when the porosity changes by less than this over a window.");
  prm.declare_entry("Stress", "0", Patterns::Double(0, max_double),
                    "Compaction stress of the top platen (Pa); 0 uses Loading/Confining stress.");
  prm.declare_entry("Maximum steps", "1000000", Patterns::Integer(1),
                    "Reaching it before the target or rest stops the run with an error.");
  prm.leave_subsection();
}

void PreparationParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  method = prm.get("Method") == "compaction" ? PreparationMethod::compaction : PreparationMethod::none;
  friction = prm.get_double("Friction");
  target_porosity = prm.get_double("Target porosity");
  stress = prm.get_double("Stress");
  porosity_tolerance = prm.get_double("Porosity tolerance");
  max_steps = static_cast<unsigned int>(prm.get_integer("Maximum steps"));
  prm.leave_subsection();
}

// ------------------------------------------------------------------------------- Loading
void LoadingParameters::validate() const {
  require_entry(consolidation_max_steps >= consolidation_window, "Loading/Consolidation maximum steps",
                consolidation_max_steps,
                ">= Loading/Consolidation window = " + std::to_string(consolidation_window));
  require_entry(servo_window == 0.0 || servo_window >= 1.0, "Loading/Servo averaging steps", servo_window,
                "0 (hold the elastic force) or >= 1 (steps)");
}

triaxial::LoadingContext LoadingParameters::context() const {
  return triaxial::LoadingContext{strain_rate, ramp_strain, confining_stress, final_axial_strain,
                                  consolidation_max_steps};
}

void LoadingParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry(
      "Program", "monotonic", Patterns::Selection(triaxial::program_keywords()),
      "What follows the consolidation: monotonic (shear to Final axial strain), reversals "
      "(unload-reload loops at listed strains or stress ratios, subsection Reversals), cyclic (N "
      "cycles of strain or deviator about a mean, subsection Cyclic), isotropic (a list of "
      "confining pressures, each held until at rest, subsection Isotropic).  Every change of "
      "direction is as smooth as the start (Ramp strain); history.csv numbers the segments.");
  for (const triaxial::ProgramType &t : triaxial::program_types())
    if (t.subsection) {
      prm.enter_subsection(t.subsection);
      HandlerEntries entries(prm, t.subsection);
      t.declare(entries);
      prm.leave_subsection();
    }
  prm.declare_entry("Confining stress", "80e3", Patterns::Double(0, max_double),
                    "sigma_3 (Pa), > 0: consolidation brings the axial and radial stresses to it; shearing "
                    "keeps the radial stress at it (servo lateral boundary).");
  prm.declare_entry("Servo gain", "0.2", Patterns::Double(0, 1),
                    "Fraction of its force error a stress-servo wall (the platens, cylinder) removes per "
                    "step at the summed normal stiffness of its contacts, in (0, 1].");
  prm.declare_entry("Servo speed", "0.05", Patterns::Double(0, max_double),
                    "Speed limit (m/s) of the stress-servo walls, > 0.");
  prm.declare_entry(
      "Servo averaging steps", "25", Patterns::Double(0, max_double),
      "A servo wall holds its measured (total) stress on average: a slow integral of the stress "
      "error with this time constant (steps) corrects the fast loop, which acts on the elastic "
      "contact force (the viscous part follows the wall's own speed and, fed back step by step, "
      "makes the wall oscillate); about 4 / Servo gain is critically damped.  0: no integral, the "
      "elastic force is held and the viscous forces add 2-12% to sigma_3 in shear.");
  prm.declare_entry(
      "Consolidation tolerance", "0.01", Patterns::Double(0, 1),
      "Consolidated when |sigma / sigma_3 - 1| is below this for each servo platen's stress and "
      "the (servo) radial stress, averaged over a window (under the membrane the vacuum is sigma_3 "
      "exactly: the radial stress its contacts carry is reported, not waited for).");
  prm.declare_entry(
      "Consolidation unbalanced force ratio", "0.01", Patterns::Double(0, 1),
      "Consolidated (and, with Preparation/Target porosity = 0, compacted) also needs the mean net "
      "force on a particle below this fraction of the mean contact force, at the end of a window: "
      "the shear then starts from equilibrium.");
  prm.declare_entry(
      "Consolidation creep fraction", "0.01", Patterns::Double(0, 1),
      "Consolidated also needs the specimen at rest: its axial and volumetric strain rates over a "
      "window below this fraction of Loading/Strain rate (a loose specimen can creep at the "
      "shearing rate with balanced forces; the shear would then start from a moving state).");
  prm.declare_entry("Consolidation window", "2000", Patterns::Integer(1),
                    "Steps over which the stresses are averaged for each consolidation check.");
  prm.declare_entry("Consolidation maximum steps", "400000", Patterns::Integer(1),
                    "Reaching it unconsolidated stops the run with an error.");
  prm.declare_entry(
      "Consolidation platens", "both", Patterns::Selection("both|top"),
      "both: in the consolidation under sigma_3 the bottom platen is a stress servo too, moving "
      "up as the top moves down, and each platen's stress must reach sigma_3 (the specimen is "
      "compacted from both ends alike); top: the bottom stays fixed (a pedestal).  The bottom is "
      "fixed for the shear either way.  (Under the membrane, the consolidation in the mould "
      "that comes first keeps the bottom at z = 0, where the membrane is mounted.)");
  prm.declare_entry("Strain rate", "1", Patterns::Double(0, max_double),
                    "Axial strain rate of the shearing (1/s), > 0: the top platen moves at -rate H_0.  "
                    "Quasi-static needs the inertial number rate d sqrt(rho / sigma_3) below ~1e-3.");
  prm.declare_entry(
      "Ramp strain", "0.002", Patterns::Double(0, 1),
      "The top platen starts from rest and reaches the full speed -rate H_0 smoothly (half-cosine in "
      "time) when the axial strain reaches this value: a sudden start sends a stress wave of "
      "rho c v through the specimen (for steel balls at 0.1 m/s of the order of sigma_3).  The "
      "peak stress ratio is taken past the ramp.");
  prm.declare_entry("Final axial strain", "0.05", Patterns::Double(0, 1),
                    "Shearing ends at this axial strain, in (0, 1] (measured from the consolidated height).");
  prm.leave_subsection();
}

void LoadingParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  confining_stress = prm.get_double("Confining stress");
  servo_gain = prm.get_double("Servo gain");
  servo_speed = prm.get_double("Servo speed");
  servo_window = prm.get_double("Servo averaging steps");
  consolidation_unbalanced = prm.get_double("Consolidation unbalanced force ratio");
  consolidation_creep = prm.get_double("Consolidation creep fraction");
  ramp_strain = prm.get_double("Ramp strain");
  consolidation_tolerance = prm.get_double("Consolidation tolerance");
  consolidation_window = static_cast<unsigned int>(prm.get_integer("Consolidation window"));
  consolidation_max_steps = static_cast<unsigned int>(prm.get_integer("Consolidation maximum steps"));
  both_platens = prm.get("Consolidation platens") == "both";
  strain_rate = prm.get_double("Strain rate");
  final_axial_strain = prm.get_double("Final axial strain");
  program_name = prm.get("Program");
  for (const triaxial::ProgramType &t : triaxial::program_types())
    if (program_name == t.keyword) {
      if (t.subsection)
        prm.enter_subsection(t.subsection);
      HandlerEntries entries(prm, t.subsection ? t.subsection : "");
      program = t.make(entries, context());
      if (t.subsection)
        prm.leave_subsection();
    }
  prm.leave_subsection();
}

// -------------------------------------------------------------------------------- Output
void OutputParameters::validate() const {
  if (unit == IntervalUnit::steps)
    require_entry(interval >= 1.0 && interval == std::floor(interval), "Output/Interval", interval,
                  "a whole number of steps >= 1 (Interval unit = steps)");
}

void OutputParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Interval", "1000", Patterns::Double(0, max_double),
                    "Between rows of history.csv, in Interval unit, > 0; the stresses of a row are averaged "
                    "over the interval.");
  prm.declare_entry("Interval unit", "steps", Patterns::Selection("steps|seconds"),
                    "steps or seconds of simulated time (rounded to whole steps, at least 1).");
  prm.declare_entry(
      "Final packing", "final_packing.csv", Patterns::FileName(Patterns::FileName::output),
      "The final packing (positions wrapped into the wedge), a file name in the output directory: "
      ".csv (CSV text) or .h5 / .hdf5 (HDF5), not history.csv or summary.json.  An interrupted run "
      "(SIGINT, SIGTERM) writes the packing it reached.");
  prm.declare_entry(
      "Snapshot rows", std::to_string(OutputParameters().snapshot_rows), Patterns::Integer(0),
      "A snapshot of the specimen every this many history rows and at the end of each stage: "
      "results_NNNNN.h5 (particles, contacts, membrane), listed in results.h5 and results.xdmf "
      "(ParaView), and with the membrane membrane_NNNNN.vtu in membrane.pvd; 0 = none (results.h5 "
      "then holds the history only).");
  prm.declare_entry(
      "Profile height bins", std::to_string(OutputParameters().height_bins), Patterns::Integer(0, 1000),
      "At each snapshot, profiles along the height in this many equal slices between the platens "
      "(porosity, coordination, Love-Weber sigma_zz, sigma_rr, sigma_theta and q, mean particle "
      "rotation since the stage began, the membrane's radial displacement) into profiles.csv and "
      "the snapshot's /profiles; 0 = none.");
  prm.declare_entry(
      "Progress interval", number(OutputParameters().progress_interval), Patterns::Double(0, max_double),
      "Wall-clock seconds between progress lines when stdout is a file or a pipe (on a terminal one "
      "line per stage is updated in place; --quiet prints none); > 0.");
  prm.declare_entry(
      "Energy balance", OutputParameters().energy_balance ? "true" : "false", Patterns::Bool(),
      "Book the particles' energies every step (kinetic, elastic, dissipated, the work of the "
      "platens, the cylinder and the membrane) for history.csv's energy_balance_error (7% of the "
      "stepping's time on the wedge_triaxial example, one thread); false: the column is empty "
      "(nan) and the books cost nothing; the results are the same bits either way.");
  prm.declare_entry(
      "Plots", OutputParameters().plots ? "true" : "false", Patterns::Bool(),
      "At the end, stress_strain.png (the stress ratio and the volumetric strain against the axial "
      "strain) and profiles.png (the height profiles), by scripts/plot_results.py with Debian's "
      "python3-matplotlib; skipped with a message where it is missing.");
  prm.declare_entry(
      "Profile radial bins", std::to_string(OutputParameters().radial_bins), Patterns::Integer(0, 1000),
      "The same along the radius in this many annuli of equal width out to the lateral boundary; 0 = "
      "none.");
  prm.leave_subsection();
}

void OutputParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  interval = prm.get_double("Interval");
  unit = prm.get("Interval unit") == "seconds" ? IntervalUnit::seconds : IntervalUnit::steps;
  final_packing = prm.get("Final packing");
  snapshot_rows = static_cast<unsigned int>(prm.get_integer("Snapshot rows"));
  plots = prm.get_bool("Plots");
  energy_balance = prm.get_bool("Energy balance");
  progress_interval = prm.get_double("Progress interval");
  height_bins = static_cast<unsigned int>(prm.get_integer("Profile height bins"));
  radial_bins = static_cast<unsigned int>(prm.get_integer("Profile radial bins"));
  prm.leave_subsection();
}

// ------------------------------------------------------------------------------ Numerics
void NumericsParameters::declare_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  prm.declare_entry("Time step factor", "0.2", Patterns::Double(0, 1),
                    "dt = factor * critical step, factor in (0, 1] (Rayleigh T_R for Hertz, sqrt(2 m/k) for "
                    "linear: two equal spheres, reduced mass m/2).");
  prm.declare_entry("Consolidation damping", "0.3", Patterns::Double(0, 0.999),
                    "Cundall local damping alpha in [0, 1) during consolidation (dF = -alpha |F| sgn v).");
  prm.declare_entry("Shear damping", "0", Patterns::Double(0, 0.999),
                    "Cundall local damping alpha in [0, 1) during shearing.");
  prm.declare_entry("Seed", "2026", Patterns::Integer(0), "Seed of the random packing generation.");
  prm.declare_entry("Threads", "1", Patterns::Integer(1, 1024),
                    "OpenMP threads; results are deterministic for a given count.  Capped, with a warning on "
                    "stderr, at the cores this process may run on (sched_getaffinity): more threads than "
                    "cores only slow the run down.  A waiting thread spins 1500 iterations, then sleeps "
                    "(GOMP_SPINCOUNT=1500 unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set), so that a core "
                    "shared with another process is not burnt spinning; beside a busy process 1 thread is "
                    "faster than 2 (README).");
  prm.leave_subsection();
}

void NumericsParameters::parse_parameters(ParameterHandler &prm) {
  prm.enter_subsection(section);
  time_step_factor = prm.get_double("Time step factor");
  consolidation_damping = prm.get_double("Consolidation damping");
  shear_damping = prm.get_double("Shear damping");
  seed = static_cast<unsigned long>(prm.get_integer("Seed"));
  threads = static_cast<unsigned int>(prm.get_integer("Threads"));
  prm.leave_subsection();
}

// ---------------------------------------------------------------------------- All of it
void TriaxialParameters::validate() const {
  check_entries(*this);
  geometry.validate();
  particles.validate();
  preparation.validate();
  loading.validate();
  output.validate();
  membrane.validate();
  if (loading.program->stage() == triaxial::Stage::isotropic && lateral.type == LateralKind::fixed_cylinder)
    throw EntryError("Loading/Program",
                     "Loading/Program = isotropic needs a lateral boundary that follows the "
                     "pressure: Lateral boundary/Type = membrane or rigid cylinder (in a fixed "
                     "cylinder the path is oedometric)");
  if (preparation.method == PreparationMethod::compaction && preparation.target_porosity > 0.0 &&
      particles.source == PackingSource::generation)
    require_entry(preparation.target_porosity < particles.porosity, "Preparation/Target porosity",
                  preparation.target_porosity,
                  "below Particles/Porosity = " + std::to_string(particles.porosity) +
                      " (compaction densifies the generated packing)");
  // A membrane finer than the contact spacing has shapes (between the contacts' points) that no
  // particle holds: its quasi-static equilibrium is then singular (measured on the physical
  // specimen's 5 mm balls: 5 mm cells fail in the consolidation, 5.5 mm stop in the shear at
  // the speed limit, 6 and 7 mm re-solve 46% and 32% of their exchanges held at it; 10 mm
  // cells work).  The largest size is that of the generated sizes, or of the packing file's
  // spheres (the file read here for it, so that the run does not start; it is read again for
  // the specimen).
  if (lateral.membrane() && membrane.mesh.element_size > 0.0) {
    double d = 0.0;
    if (particles.source == PackingSource::file) {
      const dem::PackingData packing = read_packing_file(particles.file);
      for (const double r : packing.radii)
        d = std::max(d, 2.0 * r);
    } else
      d = particles.size_kind == SizeKind::uniform
              ? particles.max_diameter
              : *std::max_element(particles.diameters.begin(), particles.diameters.end());
    require_entry(membrane.mesh.element_size >= 1.5 * d, "Membrane/Mesh/Element size",
                  membrane.mesh.element_size,
                  ">= 1.5 x the largest particle diameter (" + std::to_string(1.5 * d) + " m" +
                      (particles.source == PackingSource::file ? " in " + particles.file : std::string()) +
                      "), or 0 (twice it): a membrane finer than its contacts has shapes no particle holds");
  }
  check_specimen_capacity(*this);
}

void TriaxialParameters::declare_parameters(ParameterHandler &prm) {
  GeometryParameters::declare_parameters(prm);
  ParticleParameters::declare_parameters(prm);
  ContactLawParameters::declare_parameters(prm);
  LateralBoundaryParameters::declare_parameters(prm);
  MembraneSectionParameters::declare_parameters(prm);
  CouplingSectionParameters::declare_parameters(prm);
  PlatenParameters::declare_parameters(prm);
  PreparationParameters::declare_parameters(prm);
  LoadingParameters::declare_parameters(prm);
  OutputParameters::declare_parameters(prm);
  NumericsParameters::declare_parameters(prm);
}

void TriaxialParameters::parse_parameters(ParameterHandler &prm) {
  geometry.parse_parameters(prm);
  particles.parse_parameters(prm);
  contact.parse_parameters(prm);
  lateral.parse_parameters(prm);
  membrane.parse_parameters(prm);
  coupling.parse_parameters(prm);
  platens.parse_parameters(prm);
  preparation.parse_parameters(prm);
  loading.parse_parameters(prm);
  output.parse_parameters(prm);
  numerics.parse_parameters(prm);
  validate();
}

namespace {
// deal.II's exceptions carry the file, line and entry in their "additional information"; what()
// adds the source location inside deal.II, which is no help to a user.
std::string information(const dealii::ExceptionBase &e) {
  std::ostringstream s;
  e.print_info(s);
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  return text;
}

// Applies "Section/Subsection/Entry=value".
void apply_override(ParameterHandler &prm, const std::string &assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    throw InputError("--set '" + assignment + "': must be \"Section/Entry=value\"");
  std::vector<std::string> path = dealii::Utilities::split_string_list(assignment.substr(0, eq), '/');
  const std::string value = dealii::Utilities::trim(assignment.substr(eq + 1));
  if (path.size() < 2)
    throw InputError("--set '" + assignment + "': must be \"Section/Entry=value\"");
  const std::string entry = path.back();
  path.pop_back();
  for (const std::string &s : path)
    prm.enter_subsection(s);
  try {
    prm.set(entry, value);
  } catch (const dealii::ExceptionBase &e) {
    throw InputError("--set '" + assignment + "': " + information(e));
  }
  for (std::size_t k = 0; k < path.size(); ++k)
    prm.leave_subsection();
}

// ParameterHandler's JSON writer escapes the names of entries and subsections (a character
// other than a letter or digit becomes _xx, its hex code).
std::string demangle(const std::string &s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] == '_' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  return out;
}

void comment(std::ostream &out, const std::string &indent, const std::string &text) {
  // Wrapped at about 100 columns so that the file stays readable.
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    if (!line.empty() && line.size() + word.size() > 96 - indent.size()) {
      out << indent << "# " << line << '\n';
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty())
    out << indent << "# " << line << '\n';
}

void print_tree(std::ostream &out, const boost::property_tree::ptree &tree, const std::string &indent) {
  for (const auto &[key, node] : tree) {
    const std::string name = demangle(key);
    if (node.count("value")) {
      comment(out, indent, node.get<std::string>("documentation"));
      comment(out, indent,
              "Default: " + node.get<std::string>("default_value") +
                  "; range: " + node.get<std::string>("pattern_description"));
      out << indent << "set " << name << " = " << node.get<std::string>("value") << "\n\n";
    } else {
      out << indent << "subsection " << name << '\n';
      print_tree(out, node, indent + "  ");
      out << indent << "end\n\n";
    }
  }
}

// Every entry of `prm` with its value, documentation, default and range, as a .prm text.
void print_handler(std::ostream &out, const ParameterHandler &prm) {
  std::stringstream json;
  prm.print_parameters(json, ParameterHandler::JSON | ParameterHandler::KeepDeclarationOrder);
  boost::property_tree::ptree tree;
  boost::property_tree::read_json(json, tree);
  print_tree(out, tree, "");
}
} // namespace

TriaxialParameters read_parameters(const std::string &file, const std::vector<std::string> &overrides) {
  ParameterHandler prm;
  TriaxialParameters::declare_parameters(prm);
  ParameterFile source(file);
  try {
    if (source.is_prm()) { // the text without a byte order mark, lines unchanged
      std::istringstream text(source.text());
      prm.parse_input(text, file);
    } else {
      prm.parse_input(file);
    }
  } catch (const dealii::ExceptionBase &e) {
    throw InputError("parameter file '" + file + "': " + information(e));
  }
  for (const std::string &o : overrides) {
    apply_override(prm, o);
    source.add_override(o);
  }
  // Either entry defines the wedge; given both and different, one would silently win.
  const char *const sectors = "Geometry/Number of sectors", *const angle = "Geometry/Wedge angle";
  prm.enter_subsection(GeometryParameters::section);
  const double theta = prm.get_double("Wedge angle"),
               n = static_cast<double>(prm.get_integer("Number of sectors"));
  prm.leave_subsection();
  if (source.is_set(sectors) && source.is_set(angle) && theta > 0.0 &&
      std::abs(360.0 / theta - n) > 1e-9 * n) {
    std::ostringstream s;
    s << source.origin(sectors) << " and " << source.origin(angle) << ": " << sectors << " = " << n << " and "
      << angle << " = " << theta << " contradict each other (360 / " << n << " = " << 360.0 / n
      << " degrees); set one of them, or Wedge angle = 0 to use the number of sectors";
    throw InputError(s.str());
  }
  TriaxialParameters p;
  try {
    p.parse_parameters(prm);
  } catch (const EntryError &e) {
    throw InputError(source.origin(e.entry()) + ": " + e.what());
  }
  // The effective parameters re-run from any folder: the packing file by its absolute path; the
  // wedge by both of its entries, consistent.
  prm.enter_subsection(ParticleParameters::section);
  if (!p.particles.file.empty())
    prm.set("File", std::filesystem::absolute(p.particles.file).lexically_normal().string());
  prm.leave_subsection();
  prm.enter_subsection(GeometryParameters::section);
  prm.set("Number of sectors", static_cast<long int>(p.geometry.n_sectors()));
  prm.leave_subsection();
  std::ostringstream effective;
  effective << "# The effective parameters of a `triaxial run` (deal.II ParameterHandler syntax): " << file;
  for (const std::string &o : overrides)
    effective << " --set '" << o << "'";
  effective << "\n# Re-run as is: triaxial run parameters.prm --output DIR\n\n";
  print_handler(effective, prm);
  p.effective = effective.str();
  return p;
}

void print_parameters(std::ostream &out) {
  ParameterHandler prm;
  TriaxialParameters::declare_parameters(prm);
  out << "# Parameters of `triaxial run` (deal.II ParameterHandler syntax), every entry at its default.\n\n";
  print_handler(out, prm);
}

} // namespace app
