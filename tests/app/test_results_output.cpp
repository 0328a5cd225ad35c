// What a `triaxial run` leaves in its folder, read as a user reads it: results.h5 with h5py,
// results.xdmf and the membrane's .vtu in ParaView, summary.json with a strict JSON parser,
// parameters.prm run again; and the outputs of a membrane run as the input of the next.  The
// Python checks (check_results_h5.py, check_results_paraview.py, beside this file) state what
// they compare and why their tolerances; a check whose tool is missing (h5py, pvpython) is
// skipped with the reason, not passed.
#include "triaxial_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace triaxial_cli;

/// The tiny specimen under the membrane to 0.5% axial strain, a snapshot every 20 rows.
fs::path membrane_run(const std::string &extra = "") {
  const std::string prm = write_file("tiny.prm", tiny_case);
  const fs::path out = work_dir() / "membrane_out";
  fs::remove_all(out);
  std::string log;
  EXPECT_EQ(
      run_triaxial("run " + prm + " --output " + out.string() +
                       " --set 'Lateral boundary/Type=membrane' --set 'Loading/Final axial strain=0.005' "
                       "--set 'Output/Snapshot rows=20' " +
                       extra,
                   log),
      0)
      << log;
  return out;
}

/// Runs a check script of this folder on `out`; skips the test when its tool is not installed.
/// Returns its exit code (0 passed, 1 failed, 77 skipped) and puts its output in `log`.
int check_code(const std::string &interpreter, const char *script, const fs::path &out, std::string &log) {
  const fs::path source = fs::path(__FILE__).parent_path() / script;
  const int status = std::system((interpreter + " " + source.string() + " " + out.string() + " > " +
                                  (work_dir() / "check.txt").string() + " 2>&1")
                                     .c_str());
  log = read_text(work_dir() / "check.txt");
  std::printf("%s", log.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool installed(const std::string &program) {
  return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

} // namespace

// results.h5 holds the history table of history.csv and a snapshot per results_NNNNN.h5, whose
// contacts give the history's Love-Weber stresses, whose profiles add up to them and whose
// membrane reads sigma_radial (check_results_h5.py); the run ends with its plots, or says why
// there are none.
TEST(ResultsOutput, Hdf5HoldsTheHistoryAndSnapshotsThatReproduceIt) {
  const fs::path out = membrane_run("--set 'Output/Plots=true'");
  const std::string run_log = read_text(work_dir() / "log.txt");
  if (run_log.find("plots skipped: python3-matplotlib is not installed") == std::string::npos) {
    EXPECT_NE(run_log.find("plots: stress_strain.png, profiles.png"), std::string::npos) << run_log;
    EXPECT_GT(fs::file_size(out / "stress_strain.png"), 10000u);
    EXPECT_GT(fs::file_size(out / "profiles.png"), 10000u);
  }
  std::string log;
  const int code = check_code("/usr/bin/python3", "check_results_h5.py", out, log);
  if (code == 77)
    GTEST_SKIP() << log;
  ASSERT_EQ(code, 0) << log;
  // The control: one value of the table 1e-3 off, and the check fails naming it.
  const hid_t file = H5Fopen((out / "results.h5").string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, "/history/sigma_axial", H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Sclose(space);
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  values.back() *= 1.001;
  H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  H5Fclose(file);
  EXPECT_EQ(check_code("/usr/bin/python3", "check_results_h5.py", out, log), 1) << log;
  EXPECT_NE(log.find("FAILED: sigma_axial row " + std::to_string(values.size() - 1)), std::string::npos)
      << log;
}

// ParaView opens results.xdmf (particles, contacts, membrane at every snapshot) and the
// membrane's .vtu, and their fields read back the final packing and sigma_radial
// (check_results_paraview.py).
TEST(ResultsOutput, ParaViewOpensTheXdmfAndReadsItsFields) {
  if (!installed("pvpython"))
    GTEST_SKIP() << "pvpython is not installed (Debian: python3-paraview)";
  const fs::path out = membrane_run();
  std::string log;
  EXPECT_EQ(check_code("pvpython", "check_results_paraview.py", out, log), 0) << log;
}

// summary.json parses with a strict parser (nlohmann::json: NaN or a bare word would throw),
// and parameters.prm, the effective parameters, runs again to the same history, byte for byte
// (a fixed seed, one thread: the run is deterministic).
TEST(ResultsOutput, ParametersPrmRerunsToTheSameHistory) {
  const std::string prm = write_file("tiny.prm", tiny_case);
  const fs::path first = work_dir() / "first", second = work_dir() / "second";
  fs::remove_all(first);
  fs::remove_all(second);
  std::string log;
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + first.string() +
                             " --set 'Loading/Final axial strain=0.004' --set 'Numerics/Threads=1' "
                             "--set 'Loading/Program=cyclic' --set 'Loading/Cyclic/Mean=0.002' "
                             "--set 'Loading/Cyclic/Amplitude=0.001' --set 'Loading/Cyclic/Cycles=1'",
                         log),
            0)
      << log;
  const nlohmann::json summary = nlohmann::json::parse(read_text(first / "summary.json"));
  EXPECT_EQ(summary.at("loading_program"), "cyclic");
  const std::string effective = read_text(first / "parameters.prm");
  EXPECT_NE(effective.find("set Program = cyclic"), std::string::npos);
  EXPECT_NE(effective.find("set Cycles = 1"), std::string::npos);
  ASSERT_EQ(run_triaxial("run " + (first / "parameters.prm").string() + " --output " + second.string(), log),
            0)
      << log;
  const std::string a = read_text(first / "history.csv"), b = read_text(second / "history.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
}

// The final packing of a membrane run starts the next run: spheres the membrane let bulge
// past Geometry/Radius start in a mould fitted to them.  A rigid cylinder of that radius
// refuses them, saying which radius to set.
TEST(ResultsOutput, AMembraneRunsFinalPackingStartsTheNextRun) {
  const fs::path out = membrane_run("--set 'Output/Snapshot rows=0'");
  const std::string packing = (out / "final_packing.csv").string();
  const std::string prm = write_file("again.prm", tiny_case);
  std::string log;
  const std::string from_file = " --set 'Particles/Source=file' --set 'Particles/File=" + packing + "'";
  // The membrane's specimen bulges: some sphere reaches past R = 20 mm.
  ASSERT_EQ(run_triaxial(
                "run " + prm + " --output " + (work_dir() / "again").string() + " --overwrite" + from_file +
                    " --set 'Lateral boundary/Type=membrane' --set 'Loading/Final axial strain=0.002'",
                log),
            0)
      << log;
  EXPECT_NE(log.find("past Geometry/Radius = 20.000 mm: the mould starts there"), std::string::npos) << log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + (work_dir() / "rigid").string() + from_file, log), 2)
      << log;
  EXPECT_NE(log.find("crosses the cylinder of the specimen (Geometry)"), std::string::npos) << log;
  EXPECT_NE(log.find("set Geometry/Radius to at least"), std::string::npos) << log;
}

// Defaults print as written (the shortest text that reads back as the same double: 0.15, not
// 0.14999999999999999); a membrane speed limit of 0, which would freeze the membrane, is refused
// naming the entry.
TEST(ResultsOutput, DefaultsPrintAsWrittenAndASpeedLimitOfZeroIsRefused) {
  std::string log;
  ASSERT_EQ(run_triaxial("print-parameters", log), 0);
  EXPECT_NE(log.find("set Membrane speed limit = 0.15\n"), std::string::npos);
  // No value with 12 or more digits after its decimal point.
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t eq = line.find(" = "), dot = line.find('.', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || dot == std::string::npos || line.find_first_of("#", 0) < eq)
      continue;
    std::size_t digits = 0;
    while (dot + 1 + digits < line.size() && std::isdigit(static_cast<unsigned char>(line[dot + 1 + digits])))
      ++digits;
    EXPECT_LT(digits, 12u) << line;
  }
  const std::string prm = write_file("tiny.prm", tiny_case);
  EXPECT_EQ(
      run_triaxial("run " + prm + " --output " + (work_dir() / "never").string() +
                       " --set 'Lateral boundary/Type=membrane' --set 'Coupling/Membrane speed limit=0'",
                   log),
      2);
  EXPECT_NE(log.find("Coupling/Membrane speed limit"), std::string::npos) << log;
  EXPECT_NE(log.find("> 0 (m/s)"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(work_dir() / "never"));
}

// history.csv's energy_balance_error: the books (kinetic, elastic, dissipated, the work of the
// platens, the cylinder or the membrane on the particles) close to below 1e-3 of the energy
// through them on every loading row, in the rigid cylinder and under the membrane (measured at
// most 3.2e-5 in both on the tiny specimen; a term not booked, such as the membrane's work,
// would leave percent).  With Output/Energy balance = false the column is empty (nan).
TEST(ResultsOutput, EnergyBooksCloseOnEveryLoadingRow) {
  const std::string prm = write_file("tiny.prm", tiny_case);
  for (const char *lateral : {"rigid cylinder", "membrane"}) {
    const fs::path out = work_dir() / "energy";
    fs::remove_all(out);
    std::string log, header;
    ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() +
                               " --set 'Lateral boundary/Type=" + lateral +
                               "' --set 'Loading/Final axial strain=0.01' --set 'Output/Snapshot rows=0'",
                           log),
              0)
        << log;
    double worst = 0.0;
    std::size_t rows = 0;
    for (const auto &row : read_history(out / "history.csv", header))
      if (row.at("stage") == "shear") {
        worst = std::max(worst, std::abs(std::stod(row.at("energy_balance_error"))));
        ++rows;
      }
    std::printf("%s: largest |energy_balance_error| over %zu shear rows %.2e\n", lateral, rows, worst);
    EXPECT_GT(rows, 10u);
    EXPECT_LT(worst, 1e-3) << lateral;
  }
  const fs::path out = work_dir() / "no_energy";
  fs::remove_all(out);
  std::string log, header;
  ASSERT_EQ(run_triaxial("run " + prm + " --output " + out.string() +
                             " --set 'Loading/Final axial strain=0.002' --set 'Output/Energy balance=false'",
                         log),
            0)
      << log;
  const auto rows = read_history(out / "history.csv", header);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().at("energy_balance_error"), "nan");
}
