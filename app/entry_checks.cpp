#include "entry_checks.h"

#include "entry_error.h"
#include "output_folder.h"
#include "packing_file.h"
#include "plots.h"
#include "results_file.h"

#include "dem/contact/contact_models.h"

namespace app {

namespace {
void positive(double value, const char *entry, const char *unit) {
  require_entry(value > 0.0, entry, value, std::string("> 0 (") + unit + ")");
}
void fraction(double value, const char *entry) {
  require_entry(value > 0.0 && value <= 1.0, entry, value, "in (0, 1]");
}
} // namespace

std::vector<std::string> program_outputs() {
  return {history_file,
          summary_file,
          parameters_file,
          membrane_series_file,
          membrane_snapshot_files,
          ResultsFile::table_file,
          ResultsFile::xdmf_file,
          ResultsFile::snapshot_files,
          ResultsFile::profiles_file,
          plot_files[0],
          plot_files[1]};
}

void check_entries(const TriaxialParameters &prm) {
  const GeometryParameters &g = prm.geometry;
  positive(g.radius, "Geometry/Radius", "m");
  positive(g.height, "Geometry/Height", "m");

  const ParticleParameters &p = prm.particles;
  positive(p.density, "Particles/Density", "kg/m^3");
  positive(p.youngs_modulus, "Particles/Young's modulus", "Pa");
  for (const double d : p.diameters)
    positive(d, "Particles/Diameters", "m, every class");
  positive(p.min_diameter, "Particles/Minimum diameter", "m");
  positive(p.max_diameter, "Particles/Maximum diameter", "m");

  const ContactLawParameters &c = prm.contact;
  fraction(c.restitution, "Contact law/Restitution");
  if (dem::with_contact_law(c.model, false, [](auto law) { return decltype(law)::needs_springs; })) {
    const std::string unit = std::string("N/m, Model = ") + dem::contact_model_keyword(c.model);
    positive(c.normal_stiffness, "Contact law/Normal stiffness", unit.c_str());
    positive(c.tangential_stiffness, "Contact law/Tangential stiffness", unit.c_str());
  }

  const LoadingParameters &l = prm.loading;
  positive(l.confining_stress, "Loading/Confining stress", "Pa");
  fraction(l.servo_gain, "Loading/Servo gain");
  positive(l.servo_speed, "Loading/Servo speed", "m/s");
  positive(l.consolidation_tolerance, "Loading/Consolidation tolerance", "a relative stress error");
  positive(l.strain_rate, "Loading/Strain rate", "1/s");
  positive(l.final_axial_strain, "Loading/Final axial strain", "a fraction of the consolidated height");
  // Consolidation criteria of exactly 0 are never met: the run would end at its maximum steps.
  positive(l.consolidation_unbalanced, "Loading/Consolidation unbalanced force ratio", "a force ratio");
  positive(l.consolidation_creep, "Loading/Consolidation creep fraction", "of Loading/Strain rate");
  if (prm.preparation.method == PreparationMethod::compaction)
    positive(prm.preparation.porosity_tolerance, "Preparation/Porosity tolerance", "per window");

  if (prm.lateral.membrane()) // 0 would freeze the membrane where it is mounted
    positive(prm.coupling.values.approach_speed, "Coupling/Membrane speed limit", "m/s");

  positive(prm.output.progress_interval, "Output/Progress interval", "s");
  positive(prm.output.interval, "Output/Interval", prm.output.unit == IntervalUnit::seconds ? "s" : "steps");
  fraction(prm.numerics.time_step_factor, "Numerics/Time step factor");

  if (p.source == PackingSource::file && !p.file.empty() && packing_format(p.file) == PackingFormat::unknown)
    throw EntryError("Particles/File", "Particles/File = '" + p.file + "': must end in .csv, .h5 or .hdf5");
  // A plain name: a path could leave the output folder (or name a folder that does not exist),
  // and the output folder is what --overwrite clears.
  const std::string &f = prm.output.final_packing;
  const auto refuse = [&](const std::string &why) {
    throw EntryError("Output/Final packing", "Output/Final packing = '" + f + "': " + why);
  };
  if (f.find('/') != std::string::npos || f == "." || f == "..")
    refuse("must be a file name in the output folder (--output), without '/'");
  std::string others;
  bool taken = false;
  for (const std::string &o : program_outputs()) {
    others += (others.empty() ? "" : ", ") + o;
    taken = taken || is_output(f, o);
  }
  if (taken)
    refuse("is the name of another output of the program (" + others + ")");
  if (packing_format(f) == PackingFormat::unknown)
    refuse("must end in .csv (CSV text) or .h5 / .hdf5 (HDF5)");
}

} // namespace app
