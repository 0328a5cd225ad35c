#pragma once
// The parameters of `triaxial run`, one struct per ParameterHandler section.  Each declares its
// entries (ranges in the patterns, documentation in the declaration: `print-parameters` prints
// them) and parses them back; validate() checks what a pattern cannot (consistency between
// entries) and throws common::InputError naming "Section/Entry".  Only triaxial_parameters.cpp
// includes deal.II.
#include "coupling/coupling_parameters.h"
#include "dem/system/dem_settings.h"
#include "fem/membrane/membrane_parameters.h"
#include "triaxial/loading/loading_program.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace dealii {
class ParameterHandler;
}

namespace app {

/// The specimen: the wedge 0 <= phi <= theta of the cylinder of radius R, height H.
struct GeometryParameters {
  static constexpr const char *section = "Geometry";
  double radius = 0.0505;     ///< R (m)
  double height = 0.1;        ///< H (m), the initial distance between the platens
  unsigned int sectors = 4;   ///< n: theta = 360/n degrees
  double wedge_angle_deg = 0; ///< theta (degrees); 0 = from the sectors, else 360/theta must be an integer

  unsigned int n_sectors() const; ///< n after the wedge angle is applied
  double wedge_angle() const;     ///< theta (rad)
  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

enum class SizeKind { classes, uniform };
enum class FractionBasis { number, mass };
enum class PackingSource { generation, lattice, file };

/// The spheres: material, size distribution and where the initial packing comes from.
struct ParticleParameters {
  static constexpr const char *section = "Particles";
  double density = 7800.0;       ///< kg/m^3
  double youngs_modulus = 210e9; ///< E (Pa)
  double poisson_ratio = 0.28;   ///< nu
  SizeKind size_kind = SizeKind::classes;
  std::vector<double> diameters{5e-3}; ///< class diameters (m)
  std::vector<double> fractions{1.0};  ///< class fractions, summing to 1
  FractionBasis basis = FractionBasis::number;
  double min_diameter = 4e-3, max_diameter = 6e-3; ///< uniform range (m)
  PackingSource source = PackingSource::generation;
  double porosity = 0.42; ///< target porosity of a generated packing
  std::string file;       ///< a .csv or .h5 packing (source = file)

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// The particle-particle contact law; walls use the same law with their own friction.
struct ContactLawParameters {
  static constexpr const char *section = "Contact law";
  dem::ContactModel model = dem::ContactModel::hertz_mindlin; ///< keywords: dem/contact/contact_models.h
  double friction = 0.096;                                    ///< particle-particle mu
  double restitution = 0.5;                                   ///< e, every contact
  double normal_stiffness = 1e6;                              ///< k_n (N/m), linear only
  double tangential_stiffness = 0.8e6;                        ///< k_t (N/m), linear only
  double rolling_friction = 0.0; ///< particle-particle mu_r (dimensionless); walls: 0

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

enum class LateralKind { membrane, rigid_cylinder, fixed_cylinder };

/// What confines the specimen laterally: the latex membrane under the vacuum (section
/// Membrane, coupled through section Coupling), or a rigid cylinder rho = R, a radial stress
/// servo (rigid cylinder) or fixed (fixed cylinder).
struct LateralBoundaryParameters {
  static constexpr const char *section = "Lateral boundary";
  LateralKind type = LateralKind::membrane;
  double friction = 0.0; ///< particle-cylinder mu (the rigid cylinders; the membrane's: Membrane/Contact)

  bool membrane() const { return type == LateralKind::membrane; }
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// The latex membrane: material (fem), mesh, Newton and explicit settings (fem), and its
/// contact with the particles (a penalty: the DEM's contact law with the modulus below).
struct MembraneSectionParameters {
  static constexpr const char *section = "Membrane";
  fem::MaterialParameters material;
  fem::NewtonParameters newton;
  fem::ExplicitParameters explicit_dynamics;
  /// Mesh/Element size (m; 0 = twice the largest particle diameter) and Polynomial degree; the
  /// sleeve's R, H and n are the specimen's (Geometry, fem_parameters).
  fem::MeshParameters mesh;
  double friction = 0.3;        ///< Contact/Friction, particle-membrane mu
  double contact_modulus = 2e9; ///< Contact/Contact modulus: E of the membrane in the contact law (Pa)

  /// The fem parameters for a sleeve of radius R and height H in a wedge of n sectors, with
  /// elements of about `element` (m).
  fem::MembraneParameters fem_parameters(double R, double H, unsigned int n, double element) const;
  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// The staggered DEM-membrane coupling (coupling::CouplingParameters).
struct CouplingSectionParameters {
  static constexpr const char *section = "Coupling";
  coupling::CouplingParameters values;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

struct PlatenParameters {
  static constexpr const char *section = "Platens";
  double friction = 0.228; ///< particle-platen mu

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

enum class PreparationMethod { none, compaction };

/// Densification of the specimen before the test, as laboratory specimens are densified: the
/// packing is compacted in the mould (the lateral wall fixed at R, the top platen a stress
/// servo) with a preparation friction on every contact, to a target porosity or to rest (the
/// densest state that friction allows); then the test frictions are restored, the tangential
/// histories cleared, and the consolidation follows.
struct PreparationParameters {
  static constexpr const char *section = "Preparation";
  PreparationMethod method = PreparationMethod::none;
  double friction = 0.0;            ///< mu of every contact while compacting
  double target_porosity = 0.0;     ///< 0: compact until at rest (the densest state)
  double stress = 0.0;              ///< compaction stress of the top platen (Pa); 0: Loading/Confining stress
  double porosity_tolerance = 1e-4; ///< at rest: the porosity changes less than this per window
  unsigned int max_steps = 1000000;

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// Consolidation to sigma_3, then the loading program (Program: triaxial/loading/, each
/// program's entries in its own subsection).
struct LoadingParameters {
  static constexpr const char *section = "Loading";
  double confining_stress = 80e3;           ///< sigma_3 (Pa)
  double servo_gain = 0.2;                  ///< fraction of the force error removed per step, (0, 1]
  double servo_speed = 0.05;                ///< speed limit of the servo walls (m/s)
  double servo_window = 25;                 ///< time constant (steps) of the servo's integral (StressServo)
  double consolidation_tolerance = 0.01;    ///< |sigma / sigma_3 - 1| to reach, averaged over a window
  double consolidation_unbalanced = 0.01;   ///< unbalanced force ratio to reach at the window's end
  double consolidation_creep = 0.01;        ///< strain rates to reach, as a fraction of strain_rate
  unsigned int consolidation_window = 2000; ///< steps averaged per check
  unsigned int consolidation_max_steps = 400000; ///< an unreached target is an error
  bool both_platens = true;                      ///< consolidation: both platens servos (else the top only)
  double strain_rate = 1.0;                      ///< axial strain rate (1/s)
  double ramp_strain = 0.002;                    ///< axial strain at which the platen reaches full speed
  double final_axial_strain = 0.05;              ///< shearing ends here
  /// Program's keyword, and the program made from its subsection (read and checked on parsing).
  std::string program_name = "monotonic";
  std::shared_ptr<const triaxial::LoadingProgram> program;

  /// The entries every program shares.
  triaxial::LoadingContext context() const;
  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

enum class IntervalUnit { steps, seconds };

struct OutputParameters {
  static constexpr const char *section = "Output";
  double interval = 1000; ///< between history rows, in `unit`
  IntervalUnit unit = IntervalUnit::steps;
  std::string final_packing = "final_packing.csv"; ///< in the output directory
  double progress_interval = 10.0;                 ///< s of wall time between progress lines in a log
  bool plots = true;
  bool energy_balance = true; ///< book the energies every step: history's energy_balance_error ///<
                              ///< stress_strain.png and profiles.png at the end (plots.h)
  unsigned int height_bins = 10, radial_bins = 5; ///< profiles at each snapshot; 0: none that way
  unsigned int snapshot_rows =
      20; ///< a snapshot (results_NNNNN.h5, membrane .vtu) every this many history rows; 0: none

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

struct NumericsParameters {
  static constexpr const char *section = "Numerics";
  double time_step_factor = 0.2;      ///< dt = factor * critical step
  double consolidation_damping = 0.3; ///< Cundall alpha while consolidating
  double shear_damping = 0.0;         ///< Cundall alpha while shearing
  unsigned long seed = 2026;          ///< of the packing generation
  unsigned int threads = 1;

  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

struct TriaxialParameters {
  GeometryParameters geometry;
  ParticleParameters particles;
  ContactLawParameters contact;
  LateralBoundaryParameters lateral;
  MembraneSectionParameters membrane;
  CouplingSectionParameters coupling;
  PlatenParameters platens;
  PreparationParameters preparation;
  LoadingParameters loading;
  OutputParameters output;
  NumericsParameters numerics;
  /// The run's effective parameters (the file with the overrides applied) as a .prm text that
  /// re-runs it as is: every entry, documented, Particles/File an absolute path (read_parameters).
  std::string effective;

  void validate() const;
  static void declare_parameters(dealii::ParameterHandler &prm);
  void parse_parameters(dealii::ParameterHandler &prm);
};

/// Reads a parameter file (.prm, or .json), then applies the overrides "Section/Entry=value" in
/// order.  An unknown entry or a value out of range throws common::InputError naming the file (or
/// the override), the line and the entry; so does a failed validate().
TriaxialParameters read_parameters(const std::string &file, const std::vector<std::string> &overrides);
/// Every entry with its default, pattern and documentation, as a valid .prm input file.
void print_parameters(std::ostream &out);

} // namespace app
