// The `triaxial` program end to end: a tiny wedge run, print-parameters round trip, bad input
// (exit code 2 naming file, line and entry) and --set overrides.
#include "triaxial_cli.h"
#include "triaxial_parameters.h"

#include "common/error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>

namespace {
using namespace triaxial_cli;
} // namespace

TEST(TriaxialCli, TinyWedgeRunIsPhysicallySensible) {
  const std::string prm = write_file("tiny.prm", tiny_case);
  const fs::path out = work_dir() / "tiny_out";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string(), log), 0) << log;
  EXPECT_NE(log.find("timing"), std::string::npos) << log;
  std::string header;
  const auto rows = read_history(out / "history.csv", header);
  EXPECT_EQ(header.rfind("time,stage,axial_strain,volumetric_strain,sigma_axial,sigma_radial,deviator,stress_ratio,"
                         "mean_stress,porosity,coordination_number,kinetic_energy,unbalanced_force_ratio",
                         0),
            0u)
      << header;
  std::size_t last_consolidation = 0, shear_rows = 0;
  double max_ratio = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].at("stage") == "consolidation") {
      last_consolidation = i;
    } else {
      ASSERT_EQ(rows[i].at("stage"), "shear");
      ++shear_rows;
      const double eps = std::stod(rows[i].at("axial_strain")), ratio = std::stod(rows[i].at("stress_ratio"));
      if (eps > 0.005) { // past the start-up of the platen
        EXPECT_GT(ratio, 1.0) << "row " << i;
      }
      max_ratio = std::max(max_ratio, ratio);
      // The lateral boundary holds the measured stress: sigma_radial within 1% of sigma_3 on
      // every row (measured 0.1-0.4% over seeds 1, 2, 6 and 2026; holding the elastic force
      // only gave +2-4%).
      EXPECT_NEAR(std::stod(rows[i].at("sigma_radial")), 80e3, 0.01 * 80e3) << "row " << i;
    }
  ASSERT_GT(shear_rows, 5u);
  // The shear starts from the consolidated equilibrium without a shock: the platen's speed
  // ramps up (Loading/Ramp strain = 0.2%), so the first rows stay within 2% of sigma_3
  // (measured 0.1-0.3%; a sudden start at 1/s read 9-17% high in the first row, and a shear
  // started from a creeping consolidation 15% low).
  for (std::size_t i = last_consolidation + 1; i <= last_consolidation + 2; ++i)
    EXPECT_NEAR(std::stod(rows[i].at("sigma_axial")), 80e3, 0.02 * 80e3) << "row " << i;
  EXPECT_GT(max_ratio, 1.25); // this loose specimen (n = 0.43) peaks at about 1.4
  const double n = std::stod(rows.back().at("porosity"));
  EXPECT_GT(n, 0.33);
  EXPECT_LT(n, 0.46);
  EXPECT_NEAR(std::stod(rows.back().at("axial_strain")), 0.02, 1e-3);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "final_packing.csv"));
  std::ifstream summary(out / "summary.json");
  std::stringstream s;
  s << summary.rdbuf();
  for (const char *key : {"n_particles", "wedge_angle_deg", "steps", "wall_seconds", "particle_steps_per_second",
                          "peak_stress_ratio", "axial_strain_at_peak", "version", "timing"})
    EXPECT_NE(s.str().find(std::string("\"") + key + "\""), std::string::npos) << key;
  // The shear started at rest at sigma_3 (consolidation tolerance 2%, measured 1.0000-1.0001),
  // and the peak is the material's, not the start-up's: the ratio within the ramp stays below
  // the peak past it (1.22 against 1.38-1.47).
  EXPECT_NEAR(summary_number(s.str(), "shear_start_stress_ratio"), 1.0, 0.04);
  EXPECT_LT(summary_number(s.str(), "ramp_peak_stress_ratio"), summary_number(s.str(), "peak_stress_ratio"));
  EXPECT_GE(summary_number(s.str(), "axial_strain_at_peak"), 0.002);
}

// The membrane test end to end on the tiny specimen (R = 20 mm, H = 40 mm, 3 mm balls; the
// membrane of 6 x 7 cells of 6 mm): consolidated in the mould, then under the vacuum until at
// rest, then sheared to 0.5%.  Tolerances sit above the spread of the packings of eleven seeds
// (1-10 and the default 2026) built with and without -march=native, 22 runs:
//  * the contact pressure on the membrane's middle half (sigma_radial) within 2% of sigma_3 at
//    the end of consolidation and on every shear row (the 22 runs: -0.1 .. +0.9%; a membrane
//    that does not hold the vacuum misses by tens of %);
//  * the Love-Weber average stress of the same band (the spheres whose centres lie in it, over
//    the volume it encloses) within 10% of sigma_3, axially and laterally (the 22 runs: axial
//    -4.6 .. +1.4%, lateral -2.7 .. +7.2%: a band of ~100 spheres); a band mis-measured (its
//    volume the whole specimen's, or its spheres all of them) misses by 50% or more.  The whole
//    specimen's lateral stress reads 2-6% low: its sealed ends carry part of the vacuum;
//  * the deepest membrane contact below 1.5% of r (the 22 runs: at most 0.99%);
//  * the membrane's snapshots written as a ParaView series.
// The membrane test at a fixed thread count is bit-for-bit deterministic: the contact search
// runs over the DEM's threads, each candidate row writing only its own entries, the contacts
// merged in row order.  Two runs with 2 threads give the same history.csv byte for byte.
TEST(TriaxialCli, MembraneRunAtTwoThreadsIsDeterministic) {
  const std::string prm = write_file("membrane_threads.prm", tiny_case);
  std::string histories[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = work_dir() / ("membrane_threads_" + std::to_string(k));
    fs::remove_all(out);
    std::string log;
    ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() +
                           " --set \"Lateral boundary/Type=membrane\" --set \"Loading/Final axial strain=0.002\""
                           " --set \"Numerics/Threads=2\"",
                       log),
              0)
        << log;
    histories[k] = read_text(out / "history.csv");
  }
  EXPECT_GT(histories[0].size(), 1000u);
  EXPECT_EQ(histories[0], histories[1]);
}

TEST(TriaxialCli, MembraneHoldsTheVacuum) {
  const std::string prm = write_file("membrane.prm", tiny_case);
  const fs::path out = work_dir() / "membrane_out";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() +
                         " --set \"Lateral boundary/Type=membrane\" --set \"Loading/Final axial strain=0.005\"",
                     log),
            0)
      << log;
  EXPECT_NE(log.find("the mould taken off"), std::string::npos) << log;
  EXPECT_NE(log.find("membrane and coupling:"), std::string::npos) << log;
  std::string header;
  const auto rows = read_history(out / "history.csv", header);
  EXPECT_NE(header.find(",lw_axial,lw_lateral,lw_axial_band,lw_lateral_band"), std::string::npos) << header;
  std::size_t last_consolidation = 0, shear_rows = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].at("stage") == "consolidation")
      last_consolidation = i;
    else if (rows[i].at("stage") == "shear") {
      ++shear_rows;
      EXPECT_NEAR(std::stod(rows[i].at("sigma_radial")), 80e3, 0.02 * 80e3) << "row " << i;
    }
  ASSERT_GT(shear_rows, 2u);
  const auto &c = rows.at(last_consolidation);
  std::printf("consolidated under the membrane: sigma_radial %s, sigma_axial %s, Love-Weber axial %s, lateral %s; "
              "in the middle band: axial %s, lateral %s\n",
              c.at("sigma_radial").c_str(), c.at("sigma_axial").c_str(), c.at("lw_axial").c_str(),
              c.at("lw_lateral").c_str(), c.at("lw_axial_band").c_str(), c.at("lw_lateral_band").c_str());
  EXPECT_NEAR(std::stod(c.at("sigma_radial")), 80e3, 0.02 * 80e3);
  EXPECT_NEAR(std::stod(c.at("sigma_axial")), 80e3, 0.02 * 80e3);
  EXPECT_NEAR(std::stod(c.at("lw_lateral_band")), 80e3, 0.1 * 80e3);
  EXPECT_NEAR(std::stod(c.at("lw_axial_band")), 80e3, 0.1 * 80e3);
  const std::string summary = read_text(out / "summary.json");
  EXPECT_LT(summary_number(summary, "max_overlap_over_radius"), 0.015) << summary;
  EXPECT_GT(summary_number(summary, "exchanges"), 10.0) << summary;
  // Both platens servos under the vacuum (Loading/Consolidation platens = both).  The top one
  // comes down by at least the specimen's elastic shortening, most of it in the mould, where the
  // bottom stays at z = 0 for the membrane to be mounted on: Hertz's overlap at the force
  // sigma_3 (2 r)^2 = 0.72 N on a contact of these spheres is 3.8 um, and a column of the
  // specimen has ~14 contacts: ~50 um (measured -62 um).  The bottom one, a servo once the mould
  // is off, moves whichever way the specimen's balance asks (measured +27 um built with
  // -march=native, -19 um without); held fixed it would not move at all.
  EXPECT_GT(std::abs(summary_number(summary, "bottom")), 1e-7) << summary;
  EXPECT_LT(summary_number(summary, "top"), -5e-6) << summary;
  EXPECT_TRUE(fs::exists(out / "membrane.pvd"));
  EXPECT_TRUE(fs::exists(out / "membrane_00000.vtu"));
  const std::string pvd = read_text(out / "membrane.pvd");
  EXPECT_NE(pvd.find("membrane_00000.vtu"), std::string::npos) << pvd;
}

// The membrane contacts' forces held between evaluations (Coupling/Contact hold, automatic)
// against their evaluation at every step (Contact hold = 1): the tiny case with steel-stiff
// spheres (E = 200 GPa, so that its contact period spans ~260 DEM steps, as in the physical
// specimen: the automatic hold is 4), sheared to 3%.  The means over 1-3% strain: measured
// |difference| 2.9e-4 (ratio), 2.8e-4 (sigma_axial), 1e-5 (sigma_radial), 6e-4 (eps_v), a
// round-off control (the latex's modulus x (1 + 7e-13)) 1e-5 .. 3e-5.  Tolerances 2e-3 (eps_v 4e-3):
// above the holding's own effect, below its defects (the forces applied as one impulse of the
// window: the physical specimen's sigma_radial -2.0% at 4 steps; a held step not counted in the
// loads takes a quarter of the contacts' load off the membrane).
TEST(TriaxialCli, MembraneContactsHeldAsEvaluatedEveryStep) {
  const std::string prm = write_file("membrane_hold.prm", tiny_case);
  const std::string common = " --set \"Lateral boundary/Type=membrane\" --set \"Particles/Young's modulus=200e9\""
                             " --set \"Loading/Final axial strain=0.03\" --set \"Output/Snapshot rows=0\"";
  std::map<std::string, double> means[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = work_dir() / (k == 0 ? "every_step" : "held");
    fs::remove_all(out);
    std::string log;
    ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() + common +
                           (k == 0 ? " --set \"Coupling/Contact hold=1\"" : ""),
                       log),
              0)
        << log;
    const std::string summary = read_text(out / "summary.json");
    EXPECT_EQ(summary_number(summary, "contact_hold_steps"), k == 0 ? 1.0 : 4.0) << summary;
    std::string header;
    int n = 0;
    for (const auto &row : read_history(out / "history.csv", header)) {
      const double strain = std::stod(row.at("axial_strain"));
      if (row.at("stage") != "shear" || strain < 0.01 || strain > 0.03)
        continue;
      ++n;
      for (const char *column : {"stress_ratio", "sigma_axial", "sigma_radial", "volumetric_strain"})
        means[k][column] += std::stod(row.at(column));
    }
    ASSERT_GT(n, 100);
    for (auto &[column, sum] : means[k])
      sum /= n;
  }
  for (const char *column : {"stress_ratio", "sigma_axial", "sigma_radial"})
    EXPECT_NEAR(means[1][column], means[0][column], 2e-3 * std::abs(means[0][column])) << column;
  EXPECT_NEAR(means[1]["volumetric_strain"], means[0]["volumetric_strain"],
              4e-3 * std::abs(means[0]["volumetric_strain"]));
}

namespace {
// Runs the tiny case under the membrane with `sets` (--set options) into `name`_out and
// expects the run stopped as a numerical instability (exit 3) whose message contains `what`.
void expect_membrane_instability(const std::string &name, const std::string &sets, const std::string &what) {
  const std::string prm = write_file(name + ".prm", tiny_case);
  const fs::path out = work_dir() / (name + "_out");
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + out.string() + " --set \"Lateral boundary/Type=membrane\"" + sets,
                     log),
            3)
      << log;
  EXPECT_NE(log.find("numerical instability at step"), std::string::npos) << log;
  EXPECT_NE(log.find(what), std::string::npos) << log;
}
} // namespace

// A coupling interval far too long for the contacts is detected and reported (exit 3, naming
// the step and what went wrong), not left silently wrong: 5,000 steps (~250x the automatic
// interval) move the membrane's edges with the shearing platen by ~0.2 mm per interval, ten
// overlaps.  (In the consolidation such an interval is stable but not accurate: the specimen
// came to rest with 76 kPa on the membrane, the automatic interval with 79 kPa; hence the
// looser consolidation tolerance here.)
TEST(TriaxialCli, MembraneIntervalTooLongIsAnInstability) {
  expect_membrane_instability("membrane_long",
                              " --set \"Coupling/Interval=5000\" --set \"Loading/Consolidation tolerance=0.1\"",
                              "coupling interval of 5000 DEM steps is too long");
}

// A membrane speed limit below the specimen's own speed is detected and reported (exit 3), not
// left silently wrong: at 0.02 m/s the membrane, scaled back to it, cannot follow the tiny
// specimen sheared at 1/s, which presses on it with 1.26 times the vacuum's load by 0.4% strain
// (unchecked, sigma_radial read 148 kPa for 80 over 1-3%); at the default 0.15 m/s
// (MembraneHoldsTheVacuum) the contacts carry at most 1.03 of it.
TEST(TriaxialCli, MembraneSpeedLimitTooLowIsAnInstability) {
  expect_membrane_instability("membrane_slow",
                              " --set \"Coupling/Membrane speed limit=0.02\" --set \"Loading/Final axial strain=0.01\"",
                              "the membrane cannot follow the specimen at Coupling/Membrane speed limit = 0.02 m/s");
}

// Scheme 1, the explicit dynamic membrane under lagged loads: stable at its automatic interval
// (capped at 0.5 / omega of the lightest node on the stiffest contact: 1 DEM step here), and
// an interval of 50 steps is caught at its first exchange (the membrane moved 0.13 mm, eleven
// overlaps: the lagged loads overshoot).
TEST(TriaxialCli, MembraneExplicitSchemeStableOnlyWithinItsInterval) {
  const std::string prm = write_file("membrane_explicit.prm", tiny_case);
  const std::string common = " --set \"Lateral boundary/Type=membrane\" --set \"Coupling/Scheme=explicit\""
                             " --set \"Membrane/Explicit dynamics/Mass damping=1000\""
                             " --set \"Loading/Final axial strain=0.005\"";
  std::string log;
  const fs::path out = work_dir() / "explicit_out";
  fs::remove_all(out);
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() + common, log), 0) << log;
  std::string header;
  for (const auto &row : read_history(out / "history.csv", header))
    if (row.at("stage") == "shear") {
      EXPECT_NEAR(std::stod(row.at("sigma_radial")), 80e3, 0.03 * 80e3);
    }
  const fs::path long_out = work_dir() / "explicit_long_out";
  fs::remove_all(long_out);
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + long_out.string() + common + " --set \"Coupling/Interval=50\"", log),
            3)
      << log;
  EXPECT_NE(log.find("coupling interval of 50 DEM steps is too long"), std::string::npos) << log;
}

TEST(TriaxialCli, PrintParametersParsesBack) {
  std::string printed;
  ASSERT_EQ(run_triaxial("print-parameters", printed), 0);
  EXPECT_NE(printed.find("set Confining stress = 80e3"), std::string::npos);
  EXPECT_NE(printed.find("range: [Double 0...1"), std::string::npos);
  const std::string path = write_file("printed.prm", printed);
  const app::TriaxialParameters p = app::read_parameters(path, {});
  const app::TriaxialParameters defaults;
  EXPECT_EQ(p.geometry.radius, defaults.geometry.radius);
  EXPECT_EQ(p.loading.confining_stress, defaults.loading.confining_stress);
  EXPECT_EQ(p.platens.friction, defaults.platens.friction);
  EXPECT_EQ(p.numerics.seed, defaults.numerics.seed);
}

TEST(TriaxialCli, UnknownEntryExitsWithCode2NamingFileLineAndEntry) {
  const std::string path = write_file("unknown.prm", "subsection Geometry\n  set Radius = 0.02\n  set Raduis = 1\nend\n");
  std::string log;
  EXPECT_EQ(run_triaxial("run " + path + " --output " + (work_dir() / "never").string(), log), 2);
  EXPECT_NE(log.find("unknown.prm"), std::string::npos) << log;
  EXPECT_NE(log.find("Line <3>"), std::string::npos) << log;
  EXPECT_NE(log.find("Raduis"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(work_dir() / "never"));
}

TEST(TriaxialCli, ValueOutOfRangeExitsWithCode2NamingFileLineAndEntry) {
  const std::string path = write_file("range.prm", "subsection Loading\n\n  set Consolidation tolerance = 1.5\nend\n");
  std::string log;
  EXPECT_EQ(run_triaxial("run " + path, log), 2);
  EXPECT_NE(log.find("range.prm"), std::string::npos) << log;
  EXPECT_NE(log.find("Line <3>"), std::string::npos) << log;
  EXPECT_NE(log.find("Consolidation tolerance"), std::string::npos) << log;
  EXPECT_NE(log.find("Double 0...1"), std::string::npos) << log;
}

TEST(TriaxialCli, SetOverridesTheFile) {
  const std::string path = write_file("set.prm", tiny_case);
  const app::TriaxialParameters p =
      app::read_parameters(path, {"Loading/Confining stress=50e3", "Geometry/Number of sectors = 8"});
  EXPECT_EQ(p.loading.confining_stress, 50e3);
  EXPECT_EQ(p.geometry.n_sectors(), 8u);
  EXPECT_EQ(p.geometry.radius, 0.02);
  try {
    app::read_parameters(path, {"Loading/Confining stress=-1"});
    ADD_FAILURE() << "no error";
  } catch (const dem::InputError &e) {
    EXPECT_NE(std::string(e.what()).find("--set 'Loading/Confining stress=-1'"), std::string::npos) << e.what();
  }
  std::string log;
  EXPECT_EQ(run_triaxial("run " + path + " --set \"Loading/No such entry=1\"", log), 2);
  EXPECT_NE(log.find("No such entry"), std::string::npos) << log;
}

TEST(TriaxialCli, HelpAndVersion) {
  std::string out;
  EXPECT_EQ(run_triaxial("--help", out), 0);
  EXPECT_NE(out.find("triaxial run CASE.prm"), std::string::npos);
  EXPECT_EQ(run_triaxial("--version", out), 0);
  EXPECT_NE(out.find("triaxial 0."), std::string::npos);
  EXPECT_EQ(run_triaxial("frobnicate", out), 2);
}

// The other two packing sources end to end: an FCC lattice run, then a run from the lattice
// run's final packing (CSV) — the same spheres, inside the wedge, with no overlap refused.
TEST(TriaxialCli, LatticeAndFileSourcesRun) {
  // (An entry set twice in one file is refused: the shorter shear is an override.)
  const std::string prm =
      write_file("sources.prm", tiny_case) + " --set \"Loading/Final axial strain=0.002\"";
  const fs::path lattice_out = work_dir() / "lattice_out", file_out = work_dir() / "file_out";
  fs::remove_all(lattice_out);
  fs::remove_all(file_out);
  std::string log;
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + lattice_out.string() + " --set \"Particles/Source=lattice\"", log),
            0)
      << log;
  const fs::path packing = lattice_out / "final_packing.csv";
  ASSERT_TRUE(fs::exists(packing));
  std::ifstream in(packing);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);)
    ++lines;
  ASSERT_GT(lines, 100u);
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + file_out.string() + " --set \"Particles/Source=file\" --set " +
                         "\"Particles/File=" + packing.string() + "\"",
                     log),
            0)
      << log;
  std::ifstream summary(file_out / "summary.json");
  std::stringstream s;
  s << summary.rdbuf();
  EXPECT_NE(s.str().find("\"n_particles\": " + std::to_string(lines - 1)), std::string::npos) << s.str();
}

// A packing file whose sphere crosses a platen by more than the input overlap limit (2% of r)
// stops with exit code 2, naming the file, the data line and the geometry section.
TEST(TriaxialCli, PackingFileCrossingAWallExitsWithCode2) {
  const std::string csv = write_file("crossing.csv", "x,y,z,r\n0.01,0.005,0.0015,0.0015\n0.01,0.005,0.0008,0.0015\n");
  const std::string prm = write_file("crossing.prm", std::string(tiny_case) +
                                                         "subsection Particles\n  set Source = file\n  set File = " +
                                                         csv + "\nend\n");
  std::string log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + (work_dir() / "never").string(), log), 2);
  EXPECT_NE(log.find("crossing.csv: particle 1 (data line 2)"), std::string::npos) << log;
  EXPECT_NE(log.find("crosses the platens of the specimen (Geometry)"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(work_dir() / "never"));
}

// Preparation: a loose generated packing (porosity 0.44) compacted frictionless in a mould
// made taller by (1 - 0.41) / (1 - 0.44) stops at the target porosity 0.41 (within one
// consolidation window of compaction: measured 0.4090) at the specimen height (measured
// 39.90 mm for 40 mm); the test friction is then restored and the consolidation barely moves
// it (measured 0.4076).  A target below the densest state of the preparation friction (0.30;
// frictionless rest at 0.4006) is refused naming the entry, exit code 2.
TEST(TriaxialCli, PreparationCompactsToTheTargetPorosity) {
  const std::string prm = write_file(
      "prepared.prm", std::string(tiny_case) + "subsection Preparation\n  set Method = compaction\n  set Friction = 0\n"
                                               "  set Target porosity = 0.41\nend\n");
  const fs::path out = work_dir() / "prepared_out";
  fs::remove_all(out);
  std::string log;
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() + " --set \"Loading/Final axial strain=0.003\"", log), 0)
      << log;
  std::ifstream summary(out / "summary.json");
  std::stringstream s;
  s << summary.rdbuf();
  const double prepared = summary_number(s.str(), "prepared_porosity");
  EXPECT_LE(prepared, 0.41);
  EXPECT_GT(prepared, 0.40);
  EXPECT_NEAR(summary_number(s.str(), "prepared_height"), 0.04, 0.015 * 0.04);
  EXPECT_NEAR(summary_number(s.str(), "consolidated_porosity"), prepared, 0.005);
  EXPECT_GT(summary_number(s.str(), "preparation_steps"), 0.0);
  std::string header;
  const auto rows = read_history(out / "history.csv", header);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().at("stage"), "preparation");

  const fs::path never = work_dir() / "unreachable_out";
  fs::remove_all(never);
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + never.string() + " --set \"Preparation/Target porosity=0.30\"" +
                         " --set \"Loading/Final axial strain=0.003\"",
                     log),
            2)
      << log;
  EXPECT_NE(log.find("Preparation/Target porosity = 0.3"), std::string::npos) << log;
  const std::size_t rest = log.find("came to rest at porosity ");
  ASSERT_NE(rest, std::string::npos) << log;
  EXPECT_NEAR(std::stod(log.substr(rest + 25)), 0.40, 0.01) << log;
}
