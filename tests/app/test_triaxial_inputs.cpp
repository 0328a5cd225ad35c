// The inputs and outputs of `triaxial run` checked before any work: every bad input
// stops with exit code 2 naming the file and line (or the --set override) and "Section/Entry"
// with its range; the output folder and file names; threads; progress; SIGINT / SIGTERM.
#include "triaxial_cli.h"

#include "entry_checks.h"
#include "output_folder.h"
#include "packing_hdf5.h"
#include "packing_overlaps.h"
#include "thread_limit.h"
#include "triaxial_parameters.h"

#include "common/error.h"
#include "dem/io/packing_csv.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>
#include <unistd.h>

namespace {

using namespace triaxial_cli;

// The message of the InputError that read_parameters throws ("" and a failure if none).
std::string input_error(const std::string &path, const std::vector<std::string> &overrides = {}) {
  try {
    app::read_parameters(path, overrides);
  } catch (const common::InputError &e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

bool contains(const std::string &text, const std::string &part) {
  return text.find(part) != std::string::npos;
}

// Runs `triaxial run CASE`, which must stop before any work: exit code 2, no output folder.
// Returns the program's output.
std::string refused_before_any_work(const std::string &prm) {
  const fs::path never = work_dir() / "never";
  std::string log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + never.string(), log), 2) << log;
  EXPECT_FALSE(fs::exists(never)) << log;
  return log;
}

// The tiny case, shortened to a run of about a second (an entry set twice in a file is refused,
// so the shortening is an override).
std::string short_case() {
  return write_file("short.prm", tiny_case) + " --set \"Loading/Final axial strain=0.001\"";
}

} // namespace

// Patterns::Double(0, ...) accepts 0; these entries refuse it after parsing, naming file:line.
TEST(TriaxialInputs, ZeroWhereZeroIsMeaninglessNamesFileLineAndEntry) {
  struct Case {
    const char *section, *entry, *value, *range;
  };
  const Case cases[] = {
      {"Geometry", "Radius", "0", "> 0 (m)"},
      {"Geometry", "Height", "0", "> 0 (m)"},
      {"Particles", "Density", "0", "> 0 (kg/m^3)"},
      {"Particles", "Young's modulus", "0", "> 0 (Pa)"},
      {"Particles", "Minimum diameter", "0", "> 0 (m)"},
      {"Particles", "Maximum diameter", "0", "> 0 (m)"},
      {"Contact law", "Restitution", "0", "in (0, 1]"},
      {"Loading", "Confining stress", "0", "> 0 (Pa)"},
      {"Loading", "Servo gain", "0", "in (0, 1]"},
      {"Loading", "Servo speed", "0", "> 0 (m/s)"},
      {"Loading", "Consolidation tolerance", "0", "> 0 (a relative stress error)"},
      {"Loading", "Strain rate", "0", "> 0 (1/s)"},
      {"Loading", "Final axial strain", "0", "> 0 (a fraction of the consolidated height)"},
      {"Loading", "Consolidation unbalanced force ratio", "0", "> 0 (a force ratio)"},
      {"Loading", "Consolidation creep fraction", "0", "> 0 (of Loading/Strain rate)"},
      {"Output", "Interval", "0", "> 0 (steps)"},
      {"Numerics", "Time step factor", "0", "in (0, 1]"},
  };
  for (const Case &c : cases) {
    const std::string path = write_file("zero.prm", std::string("subsection ") + c.section + "\n  set " +
                                                        c.entry + " = " + c.value + "\nend\n");
    EXPECT_EQ(input_error(path),
              path + ":2: " + c.section + "/" + c.entry + " = 0 is out of range: must be " + c.range);
  }
  const std::string diameters =
      write_file("diameters.prm", "subsection Particles\n  set Diameters = 5e-3, 0\n"
                                  "  set Fractions = 0.5, 0.5\nend\n");
  EXPECT_EQ(input_error(diameters),
            diameters + ":2: Particles/Diameters = 0 is out of range: must be > 0 (m, every class)");
  // The stiffnesses matter for the linear law only.
  const std::string stiff =
      "subsection Contact law\n  set Model = linear\n  set Tangential stiffness = 0\nend\n";
  const std::string linear = write_file("linear.prm", stiff);
  EXPECT_EQ(
      input_error(linear),
      linear + ":3: Contact law/Tangential stiffness = 0 is out of range: must be > 0 (N/m, Model = linear)");
  const std::string compaction =
      write_file("compaction.prm",
                 "subsection Preparation\n  set Method = compaction\n  set Porosity tolerance = 0\nend\n");
  EXPECT_EQ(input_error(compaction),
            compaction + ":3: Preparation/Porosity tolerance = 0 is out of range: must be > 0 (per window)");
  const std::string hertz =
      write_file("hertz.prm", "subsection Contact law\n  set Tangential stiffness = 0\nend\n");
  EXPECT_NO_THROW(app::read_parameters(hertz, {}));
  // Rolling friction: negative values are out of the pattern; a positive one is taken.
  EXPECT_TRUE(contains(input_error(hertz, {"Contact law/Rolling friction=-0.1"}), "Rolling friction"));
  EXPECT_EQ(app::read_parameters(hertz, {"Contact law/Rolling friction=0.1"}).contact.rolling_friction, 0.1);
  EXPECT_EQ(app::read_parameters(hertz, {}).contact.model, dem::ContactModel::hertz_mindlin);
  EXPECT_EQ(app::read_parameters(linear, {"Contact law/Tangential stiffness=1e6"}).contact.model,
            dem::ContactModel::linear_spring_dashpot);

  // The program stops before any work: exit code 2, no output folder.
  const std::string rate = write_file("rate.prm", "subsection Loading\n  set Strain rate = 0\nend\n");
  const std::string log = refused_before_any_work(rate);
  EXPECT_TRUE(contains(log, "triaxial: input error: " + rate +
                                ":2: Loading/Strain rate = 0 is out of range: must be > 0 (1/s)"))
      << log;
}

TEST(TriaxialInputs, OverridesAndDefaultsAreNamedAsSuch) {
  const std::string path = write_file("origins.prm", "subsection Loading\n  set Strain rate = 0\nend\n");
  EXPECT_EQ(input_error(path, {"Loading/Strain rate = 0.5", "Loading / Servo gain=0"}),
            "--set 'Loading / Servo gain=0': Loading/Servo gain = 0 is out of range: must be in (0, 1]");
  // The last value wins, so the file's 0 is no error once overridden.
  EXPECT_NO_THROW(app::read_parameters(path, {"Loading/Strain rate=0.5"}));
  // A check between entries names the one that is out of range; here it kept its default.
  const std::string uniform =
      write_file("uniform.prm", "subsection Particles\n  set Size distribution = uniform\n"
                                "  set Minimum diameter = 8e-3\nend\n");
  EXPECT_EQ(input_error(uniform),
            uniform + " (default): Particles/Maximum diameter = 0.006 is out of range: must be "
                      ">= Particles/Minimum diameter = 0.008000 (m)");
  // deal.II's own pattern errors keep their form.
  EXPECT_TRUE(contains(input_error(path, {"Loading/Strain rate=-1"}), "--set 'Loading/Strain rate=-1'"));
}

TEST(TriaxialInputs, ByteOrderMarkIsStrippedAndLinesStayRight) {
  const std::string bom = "\xEF\xBB\xBF";
  const std::string good = write_file("bom.prm", bom + "subsection Geometry\n  set Radius = 0.03\nend\n");
  EXPECT_EQ(app::read_parameters(good, {}).geometry.radius, 0.03);
  const std::string bad =
      write_file("bom_bad.prm", bom + "# a comment\nsubsection Geometry\n  set Radius = 0\nend\n");
  EXPECT_EQ(input_error(bad), bad + ":3: Geometry/Radius = 0 is out of range: must be > 0 (m)");
  const std::string pattern =
      write_file("bom_pattern.prm", bom + "subsection Geometry\n  set Radius = -1\nend\n");
  EXPECT_TRUE(contains(input_error(pattern), "Line <2>")) << input_error(pattern);
}

TEST(TriaxialInputs, DuplicatedEntryNamesBothLines) {
  const std::string path = write_file("dup.prm", "# Geometry first\n"
                                                 "subsection Geometry\n"
                                                 "  set Height = \\\n"
                                                 "      0.05\n"
                                                 "  set Radius = 0.02   # m\n"
                                                 "end\n"
                                                 "subsection Platens\n"
                                                 "  set Friction = 0.2\n" // not the same entry as below
                                                 "end\n"
                                                 "subsection Contact law\n"
                                                 "  set Friction = 0.1\n"
                                                 "end\n"
                                                 "subsection Geometry\n"
                                                 "  set Radius = 0.03\n"
                                                 "end\n");
  std::string log;
  EXPECT_EQ(run_triaxial("run " + path, log), 2);
  EXPECT_TRUE(
      contains(log, path + ":14: Geometry/Radius is set a second time (first on line 5): keep one of them"))
      << log;
  // A continued line is reported where its `set` is.
  const std::string continued =
      write_file("continued.prm", "subsection Geometry\n  set Height = \\\n  0\nend\n");
  EXPECT_EQ(input_error(continued), continued + ":2: Geometry/Height = 0 is out of range: must be > 0 (m)");
}

// `include FILE` is followed as ParameterHandler follows it (FILE from the working directory,
// read in the subsection where the line stands): an error in the included file names that file
// and its own line, deal.II's pattern errors as well as the checks after parsing; an entry set in
// both files names both places; a file that includes itself is refused before deal.II recurses.
TEST(TriaxialInputs, IncludedFileNamesItsOwnLines) {
  const std::string inner = write_file("inner.prm", "# the shear\n  set Strain rate = 0\n");
  const std::string outer = write_file("outer.prm", "subsection Loading\n  include " + inner + "\nend\n");
  EXPECT_EQ(input_error(outer), inner + ":2: Loading/Strain rate = 0 is out of range: must be > 0 (1/s)");
  const std::string log = refused_before_any_work(outer);
  EXPECT_TRUE(contains(log, "triaxial: input error: " + inner + ":2: Loading/Strain rate = 0")) << log;

  const std::string pattern = write_file("pattern.prm", "set Strain rate = -1\n");
  const std::string outer_pattern =
      write_file("outer_pattern.prm", "subsection Loading\n  include " + pattern + "\nend\n");
  EXPECT_TRUE(contains(input_error(outer_pattern), "Line <1> of file <" + pattern + ">"))
      << input_error(outer_pattern);

  const std::string twice =
      write_file("twice.prm", "subsection Loading\n  set Strain rate = 0.1\n  include " + inner + "\nend\n");
  EXPECT_EQ(input_error(twice), inner + ":2: Loading/Strain rate is set a second time (first at " + twice +
                                    ":2): keep one of them");

  const std::string self = (work_dir() / "self.prm").string();
  write_file("self.prm", "subsection Loading\n  include " + self + "\nend\n");
  EXPECT_TRUE(contains(input_error(self), self + ":2: the file includes itself")) << input_error(self);
}

TEST(TriaxialInputs, WedgeAngleAndNumberOfSectorsTogetherAreRefused) {
  const std::string both = write_file(
      "both.prm", "subsection Geometry\n  set Number of sectors = 8\n  set Wedge angle = 90\nend\n");
  EXPECT_EQ(input_error(both),
            both + ":2 and " + both +
                ":3: Geometry/Number of sectors = 8 and Geometry/Wedge angle = 90 contradict each "
                "other (360 / 8 = 45 degrees); set one of them, or Wedge angle = 0 to use the "
                "number of sectors");
  const std::string one = write_file("one.prm", "subsection Geometry\n  set Number of sectors = 8\nend\n");
  EXPECT_TRUE(contains(input_error(one, {"Geometry/Wedge angle=90"}),
                       one + ":2 and --set 'Geometry/Wedge angle=90'"));
  // Agreeing values (and Wedge angle = 0, "use the sectors", as print-parameters writes) are no
  // contradiction.
  EXPECT_EQ(app::read_parameters(one, {"Geometry/Wedge angle=45"}).geometry.n_sectors(), 8u);
  EXPECT_EQ(app::read_parameters(one, {"Geometry/Wedge angle=0"}).geometry.n_sectors(), 8u);
  EXPECT_EQ(app::read_parameters(one, {"Geometry/Number of sectors=6"}).geometry.n_sectors(), 6u);
}

// Named before the packing generator, whose error would blame the porosity and suggest raising
// "max_iterations".
TEST(TriaxialInputs, WedgeTooNarrowForTheSpheresNamesGeometry) {
  const std::string sectors =
      write_file("sectors.prm", "subsection Geometry\n  set Number of sectors = 360\nend\n");
  const std::string log = refused_before_any_work(sectors);
  EXPECT_TRUE(contains(log, sectors +
                                ":2: Geometry/Number of sectors = 360: a 1 degree wedge of Geometry/Radius = "
                                "0.0505 m cannot hold a sphere of diameter 0.005 m (the largest of "
                                "Particles/Diameters)"))
      << log;
  EXPECT_TRUE(contains(log, "this radius allows at most Geometry/Number of sectors = 60")) << log;
  EXPECT_FALSE(contains(log, "max_iterations")) << log;
  EXPECT_FALSE(contains(log, "porosity")) << log;

  const std::string angle = write_file("angle.prm", "subsection Geometry\n  set Wedge angle = 0.5\nend\n");
  EXPECT_TRUE(contains(input_error(angle), angle + ":2: Geometry/Wedge angle = 0.5: a 0.5 degree wedge"));
  // The bound R >= r (1 + 1/sin(theta/2)) itself: 60 sectors hold d = 5 mm in R = 50.5 mm, 61 do not.
  EXPECT_NO_THROW(app::read_parameters(sectors, {"Geometry/Number of sectors=60"}));
  EXPECT_TRUE(contains(input_error(sectors, {"Geometry/Number of sectors=61"}), "cannot hold a sphere"));
  EXPECT_TRUE(contains(input_error(sectors, {"Geometry/Number of sectors=1", "Geometry/Height=0.004"}),
                       "Geometry/Height = 0.004 is out of range: must be >= the largest diameter 0.005 m"));
}

TEST(TriaxialInputs, HugeSpecimenSaysHowManySpheresBeforeAnyWork) {
  const std::string path =
      write_file("huge.prm", "subsection Geometry\n  set Radius = 10\n  set Height = 10\nend\n");
  const auto start = std::chrono::steady_clock::now();
  const std::string log = refused_before_any_work(path);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  // (1 - 0.42) (pi/4) 10^2 10 m^3 / (pi/6 (5 mm)^3) = 6.96e9
  EXPECT_TRUE(
      contains(log, path + ":2: Geometry/Radius = 10 m, Geometry/Height = 10 m: the 90 degree wedge would "
                           "take about 6.96e+09 spheres"))
      << log;
  EXPECT_TRUE(contains(log, "above the limit of 1e+07 spheres per run")) << log;
}

TEST(TriaxialInputs, PackingFileWithADuplicatedParticleNamesFileAndLines) {
  const std::string csv = write_file("dup.csv", "x,y,z,r\n0.01,0.005,0.003,0.0015\n0.012,0.009,0.01,0.0015\n"
                                                "0.01,0.005,0.003,0.0015\n");
  const std::string prm = write_file(
      "dup_particle.prm",
      std::string(tiny_case) + "subsection Particles\n  set Source = file\n  set File = " + csv + "\nend\n");
  const std::string log = refused_before_any_work(prm);
  EXPECT_TRUE(contains(
      log, csv + ": particles 0 (data line 1) and 2 (data line 3) at (0.01, 0.005, 0.003) m have "
                 "the same centre: overlap 200% of the smaller radius, above the 2% an input packing "
                 "may have"))
      << log;

  // Across the periodic planes (90 degree wedge): particle 1 turned by -90 degrees lands 1 mm
  // from particle 0; the DEM's check finds it, the message names the file.
  const std::string across =
      write_file("across.csv", "x,y,z,r\n0.01,0.0005,0.003,0.0015\n0.0005,0.01,0.003,0.0015\n");
  const std::string across_prm = write_file(
      "across.prm", std::string(tiny_case) +
                        "subsection Particles\n  set Source = file\n  set File = " + across + "\nend\n");
  const std::string across_log = refused_before_any_work(across_prm);
  EXPECT_TRUE(contains(across_log, across + ": input packing: overlap of particles 0 and 1")) << across_log;
  EXPECT_TRUE(contains(across_log, "(particle i is data line i+1)")) << across_log;

  // HDF5 rows; an overlap above the limit, one below.
  dem::PackingData p;
  p.positions = {common::Vec3(0.01, 0.005, 0.003), common::Vec3(0.0129, 0.005, 0.003),
                 common::Vec3(0.01, 0.01, 0.003)};
  p.radii = {0.0015, 0.0015, 0.0015};
  const std::string h5 = (work_dir() / "overlap.h5").string();
  try {
    app::check_packing_overlaps(h5, p, 0.02);
    ADD_FAILURE() << "no error";
  } catch (const common::InputError &e) {
    EXPECT_TRUE(contains(e.what(), h5 + ": particles 0 (row 0 of /positions) and 1 (row 1 of /positions)"))
        << e.what();
    EXPECT_TRUE(contains(e.what(), "overlap 6.667% of the smaller radius")) << e.what();
  }
  p.positions[1].x() = 0.01298; // 0.67%: within the limit
  EXPECT_NO_THROW(app::check_packing_overlaps(h5, p, 0.02));
}

// A membrane of cells finer than 1.5 x the largest sphere is refused before any work, for
// generated sizes and for a packing file's (which the membrane runs of that size failed from:
// 5 mm cells on the physical specimen's 5 mm balls exit 3 in the consolidation).
TEST(TriaxialInputs, MembraneFinerThanItsParticlesIsRefusedNamingTheEntry) {
  const std::string membrane =
      "subsection Lateral boundary\n  set Type = membrane\nend\n"
      "subsection Membrane\n  subsection Mesh\n    set Element size = 0.004\n  end\nend\n";
  const std::string generated = write_file("fine_generated.prm", membrane);
  EXPECT_EQ(input_error(generated),
            generated +
                ":6: Membrane/Mesh/Element size = 0.004 is out of range: must be >= 1.5 x the largest "
                "particle diameter (0.007500 m), or 0 (twice it): a membrane finer than its contacts has "
                "shapes no particle holds");
  // The packing file's largest sphere (d = 3.2 mm) sets the bound, not Particles/Diameters.
  const std::string csv =
      write_file("two.csv", "x,y,z,r\n0.01,0.005,0.003,0.0015\n0.012,0.009,0.01,0.0016\n");
  const std::string from_file =
      write_file("fine_file.prm",
                 membrane + "subsection Particles\n  set Source = file\n  set File = " + csv + "\nend\n");
  const std::string log = refused_before_any_work(from_file);
  EXPECT_TRUE(contains(log, from_file +
                                ":6: Membrane/Mesh/Element size = 0.004 is out of range: must be >= 1.5 x "
                                "the largest particle diameter (0.004800 m in " +
                                csv + ")"))
      << log;
  EXPECT_NO_THROW(app::read_parameters(from_file, {"Membrane/Mesh/Element size=0.00481"}));
  EXPECT_NO_THROW(app::read_parameters(from_file, {"Membrane/Mesh/Element size=0"}));
}

TEST(TriaxialInputs, OutputFileNamesAreCheckedBeforeAnyWork) {
  const char *const others =
      "is the name of another output of the program (history.csv, summary.json, parameters.prm, "
      "membrane.pvd, membrane_*.vtu, results.h5, results.xdmf, results_*.h5, profiles.csv, "
      "stress_strain.png, profiles.png)";
  const std::string path =
      write_file("names.prm", "subsection Output\n  set Final packing = packing.csv\nend\n");
  const std::pair<const char *, const char *> cases[] = {
      {"", "must end in .csv (CSV text) or .h5 / .hdf5 (HDF5)"},
      {"packing.txt", "must end in .csv (CSV text) or .h5 / .hdf5 (HDF5)"},
      {"sub/packing.csv", "must be a file name in the output folder (--output), without '/'"},
      {"../packing.csv", "must be a file name in the output folder (--output), without '/'"},
      {"history.csv", others},
      {"summary.json", others},
      {"profiles.csv", others},
      {"results.h5", others},
      {"results_00003.h5", others},
  };
  for (const auto &[name, why] : cases) {
    const std::string set = std::string("Output/Final packing=") + name;
    EXPECT_EQ(input_error(path, {set}), "--set '" + set + "': Output/Final packing = '" + name + "': " + why);
  }
  const std::string in_file =
      write_file("in_file.prm", "subsection Output\n  set Final packing = history.csv\nend\n");
  const std::string log = refused_before_any_work(in_file);
  EXPECT_TRUE(contains(log, in_file + ":2: Output/Final packing = 'history.csv'")) << log;
}

TEST(TriaxialInputs, HelpNamesOverwriteAndTheExitCodes) {
  std::string out;
  EXPECT_EQ(run_triaxial("--help", out), 0);
  EXPECT_TRUE(contains(out, "triaxial run CASE.prm [--output DIR] [--overwrite]")) << out;
  EXPECT_TRUE(contains(out, "3 numerical instability, 130 interrupted by SIGINT, 143 by SIGTERM.")) << out;
}

TEST(TriaxialInputs, ThreadsAreCappedAtTheCores) {
  std::ostringstream warnings;
  EXPECT_EQ(app::capped_threads(2, 2, warnings), 2u);
  EXPECT_EQ(warnings.str(), "");
  EXPECT_EQ(app::capped_threads(1024, 2, warnings), 2u);
  EXPECT_EQ(warnings.str(), "triaxial: warning: Numerics/Threads = 1024 is more than the 2 cores this run "
                            "may use; using 2 threads\n");
  const unsigned int cores = app::available_cores();
  EXPECT_GE(cores, 1u);
  EXPECT_LE(cores, std::thread::hardware_concurrency());
  // The program warns before any work (here: a refused output folder).
  const fs::path full = work_dir() / "full";
  fs::create_directories(full);
  std::ofstream(full / "notes.txt") << "mine\n";
  std::string log;
  EXPECT_EQ(
      run_triaxial("run " + short_case() + " --output " + full.string() + " --set \"Numerics/Threads=1024\"",
                   log),
      2);
  EXPECT_TRUE(contains(log, "triaxial: warning: Numerics/Threads = 1024 is more than the " +
                                std::to_string(cores) + " cores this run may use; using " +
                                std::to_string(cores) + " threads"))
      << log;
}

TEST(TriaxialInputs, NonEmptyOutputFolderIsRefusedUnlessOverwrite) {
  const fs::path out = work_dir() / "out";
  fs::remove_all(out);
  fs::create_directories(out);
  for (const char *name : {"history.csv", "summary.json", "final_packing.csv", "notes.txt"})
    std::ofstream(out / name) << "old\n";
  const std::string prm = short_case();
  std::string log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + out.string(), log), 2);
  EXPECT_TRUE(contains(log, "output folder '" + out.string() + "' (--output) is not empty")) << log;
  EXPECT_TRUE(contains(
      log, "give --overwrite to replace the program's own files in it (history.csv, summary.json, "
           "parameters.prm, final_packing.csv, membrane.pvd, membrane_*.vtu, results.h5, results.xdmf, "
           "results_*.h5, profiles.csv, stress_strain.png, profiles.png)"))
      << log;
  EXPECT_EQ(read_text(out / "summary.json"), "old\n");

  // A rerun that fails (consolidation not reached: exit 1) leaves no old summary beside its
  // new history: --overwrite removed the program's files first, and nothing else.
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + out.string() +
                             " --overwrite --set \"Loading/Consolidation maximum steps=1000\"",
                         log),
            1)
      << log;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "final_packing.csv"));
  EXPECT_NE(read_text(out / "history.csv"), "old\n");
  EXPECT_EQ(read_text(out / "notes.txt"), "old\n");

  EXPECT_EQ(run_triaxial("run " + prm + " --output " + out.string() + " --overwrite", log), 0) << log;
  EXPECT_TRUE(contains(read_text(out / "summary.json"), "\"completed\": true"))
      << read_text(out / "summary.json");
  EXPECT_EQ(read_text(out / "notes.txt"), "old\n");
}

TEST(TriaxialInputs, OutputFolderThatCannotBeWrittenIsRefusedBeforeAnyWork) {
  const std::string file = write_file("a_file", "not a folder\n");
  const std::string prm = short_case();
  std::string log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + file + "/out", log), 2);
  EXPECT_TRUE(contains(log, "output folder '" + file + "/out' (--output) cannot be created")) << log;
  EXPECT_FALSE(contains(log, "specimen:")) << log; // no packing was made
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + file, log), 2);
  EXPECT_TRUE(contains(log, "output folder '" + file + "' (--output) exists and is not a folder")) << log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output /proc/triaxial_out", log), 2);
  EXPECT_TRUE(contains(log, "output folder '/proc/triaxial_out' (--output) cannot be")) << log;
  // The check leaves nothing behind: a missing folder is created for the test and removed.
  const fs::path nested = work_dir() / "a" / "b";
  fs::remove_all(work_dir() / "a");
  EXPECT_NO_THROW(app::OutputFolder(nested.string(), {"history.csv"}, false));
  EXPECT_FALSE(fs::exists(work_dir() / "a"));
}

TEST(TriaxialInputs, FinalPackingInHdf5AndProgressDuringConsolidation) {
  const fs::path out = work_dir() / "h5_out";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(run_triaxial("run " + short_case() + " --output " + out.string() +
                             " --set \"Output/Final packing=final.h5\"",
                         log),
            0)
      << log;
  const std::string summary = read_text(out / "summary.json");
  EXPECT_TRUE(contains(summary, "\"completed\": true,\n  \"interrupted\": false,")) << summary;
  const dem::PackingData p = app::read_packing_hdf5((out / "final.h5").string());
  EXPECT_TRUE(contains(summary, "\"n_particles\": " + std::to_string(p.size()) + ",")) << summary;
  EXPECT_TRUE(p.has_motion());
  // The log's progress: the stage's first window at once, its figures against the targets.
  EXPECT_TRUE(contains(log, "  consolidation: step 1000, axial strain ")) << log;
  EXPECT_TRUE(contains(log, " steps/s, ETA unknown; sigma_axial/target - 1 = ")) << log;
  EXPECT_TRUE(contains(log, ", unbalanced force ratio ")) << log;
}

// Progress: on a terminal (script(1) gives the program one) a line per stage rewritten in place
// (carriage returns, erased to its end), the loading's with its time left; --quiet prints no
// progress, only the stages' results.
TEST(TriaxialInputs, ProgressOnATerminalAndQuietInALog) {
  const std::string prm = write_file("progress.prm", tiny_case);
  const fs::path tty = work_dir() / "tty.txt";
  const std::string command = "script -qec \"" + std::string(TRIAXIAL_EXE) + " run " + prm + " --output " +
                              (work_dir() / "tty_out").string() +
                              " --overwrite --set 'Loading/Final axial strain=0.005'" + "\" /dev/null > " +
                              tty.string() + " 2>&1";
  if (std::system("command -v script > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "script(1) is not installed (Debian: bsdutils)";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(tty);
  const std::string terminal = read_text(tty);
  EXPECT_TRUE(contains(terminal, "\r  consolidation: step ")) << terminal;
  EXPECT_TRUE(contains(terminal, "\033[K")) << terminal;
  EXPECT_TRUE(contains(terminal, " steps/s, ETA ")) << terminal;
  EXPECT_FALSE(contains(terminal, "sigma_axial/target - 1")) << terminal; // the log's detail only
  std::string log;
  ASSERT_EQ(run_triaxial("run " + short_case() + " --output " + (work_dir() / "quiet").string() +
                             " --overwrite --quiet",
                         log),
            0)
      << log;
  EXPECT_FALSE(contains(log, "  consolidation: step")) << log;
  EXPECT_FALSE(contains(log, "  shear: ")) << log;
  EXPECT_TRUE(contains(log, "consolidated after ")) << log;
  EXPECT_TRUE(contains(log, "peak stress ratio ")) << log;
}

namespace {
// Starts the program in the background with stdout + stderr to `log`; returns its pid.
// `env`: arguments of env(1) before the program (the pid stays the program's: sh and env exec).
pid_t start(const std::string &args, const fs::path &log, const std::string &env) {
  const std::string command =
      "exec env " + env + " " + std::string(TRIAXIAL_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char *>(nullptr));
    _exit(127);
  }
  return pid;
}

// Sends `signal` once the history has `rows` rows and the log shows progress; returns the exit
// code (-1 if the run did not stop within a minute).  `environment`: the running program's,
// NUL-separated (/proc/PID/environ).
int interrupt_after_rows(pid_t pid, const fs::path &history, const fs::path &log, std::size_t rows,
                         int signal, std::string &environment) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  auto lines = [&] {
    const std::string text = read_text(history);
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  };
  // Line-buffered stdout: the progress lines are in the log while the run goes on (fully
  // buffered, these few hundred bytes would wait in the buffer until exit).
  while ((lines() < rows + 1 || !contains(read_text(log), "  consolidation: step")) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  environment = read_text("/proc/" + std::to_string(pid) + "/environ");
  kill(pid, signal);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A slow shear (strain rate 0.02/s: ~1e6 steps) into `out`, stopped by `signal` in its first
// `rows` rows; returns the exit code.  `environment`: as interrupt_after_rows.
int interrupted_run(int signal, std::size_t rows, const fs::path &out, const fs::path &log,
                    std::string &environment, const std::string &env) {
  fs::remove_all(out);
  const pid_t pid = start("run " + write_file("slow.prm", tiny_case) + " --output " + out.string() +
                              " --set \"Loading/Strain rate=0.02\"",
                          log, env);
  return pid > 0 ? interrupt_after_rows(pid, out / "history.csv", log, rows, signal, environment) : -1;
}
} // namespace

TEST(TriaxialInputs, SigintWritesTheStateReachedAndExits130) {
  const fs::path out = work_dir() / "out", log = work_dir() / "run.log";
  std::string environment;
  EXPECT_EQ(interrupted_run(SIGINT, 20, out, log, environment, "-u OMP_WAIT_POLICY -u GOMP_SPINCOUNT"), 130)
      << read_text(log);
  // The program re-executed itself with a bounded OpenMP spin (thread_limit.h).
  EXPECT_TRUE(contains(environment, std::string("GOMP_SPINCOUNT=") + app::wait_spin_count + '\0'))
      << environment;
  EXPECT_TRUE(contains(read_text(log), "interrupted by signal 2 after ")) << read_text(log);
  const std::string summary = read_text(out / "summary.json");
  EXPECT_TRUE(contains(summary, "\"completed\": false,\n  \"interrupted\": true,")) << summary;
  const dem::PackingData p = dem::read_packing_csv((out / "final_packing.csv").string());
  EXPECT_TRUE(contains(summary, "\"n_particles\": " + std::to_string(p.size()) + ",")) << summary;
  EXPECT_GT(p.size(), 400u);
  // Complete rows only: every line ends with a newline and has all the header's columns.
  const std::string history = read_text(out / "history.csv");
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.back(), '\n');
  std::istringstream lines(history);
  std::string header;
  std::getline(lines, header);
  const auto commas = std::count(header.begin(), header.end(), ',');
  EXPECT_EQ(commas, 19); // 20 columns
  std::size_t n = 1;
  for (std::string line; std::getline(lines, line); ++n)
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), commas) << "line " << n + 1 << ": " << line;
  EXPECT_GE(n, 21u);
}

TEST(TriaxialInputs, SigtermExits143) {
  const fs::path out = work_dir() / "out", log = work_dir() / "run.log";
  std::string environment;
  EXPECT_EQ(interrupted_run(SIGTERM, 5, out, log, environment, "-u GOMP_SPINCOUNT OMP_WAIT_POLICY=ACTIVE"),
            143)
      << read_text(log);
  // The user's own OpenMP wait is kept: no spin count added.
  EXPECT_TRUE(contains(environment, std::string("OMP_WAIT_POLICY=ACTIVE") + '\0')) << environment;
  EXPECT_FALSE(contains(environment, "GOMP_SPINCOUNT=")) << environment;
  EXPECT_TRUE(contains(read_text(out / "summary.json"), "\"interrupted\": true")) << read_text(log);
  EXPECT_TRUE(fs::exists(out / "final_packing.csv"));
}
