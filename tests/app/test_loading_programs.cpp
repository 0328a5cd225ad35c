// The loading programs (Loading/Program) end to end on the tiny DEM-only case of triaxial_cli.h
// (~500 soft spheres in the rigid cylinder, a few seconds a run): where the programs turn, what
// they hold, how the history and summary.json mark the turns, and the input they refuse before
// any work.
#include "triaxial_cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace triaxial_cli;
using Row = std::map<std::string, std::string>;

double value(const Row &row, const std::string &column) { return std::stod(row.at(column)); }

struct Result {
  int exit_code = -1;
  std::string log;
  nlohmann::json summary;
  std::vector<Row> shear; ///< the loading's history rows
};

/// The tiny case with the overrides, its history every 100 steps.
Result run_program(const std::vector<std::string> &sets) {
  const std::string prm = write_file("tiny.prm", tiny_case);
  const fs::path out = work_dir() / "out";
  fs::remove_all(out);
  std::string args = "run " + prm + " --output " + out.string() + " --set Output/Interval=100";
  for (const std::string &s : sets)
    args += " --set '" + s + "'";
  Result r;
  r.exit_code = run_triaxial(args, r.log);
  if (r.exit_code != 0)
    return r;
  r.summary = nlohmann::json::parse(read_text(out / "summary.json"));
  std::string header;
  for (const Row &row : read_history(out / "history.csv", header))
    if (row.at("stage") == "shear" || row.at("stage") == "isotropic")
      r.shear.push_back(row);
  return r;
}

/// The axial strain of one output interval at full speed: rate * interval * dt (Strain rate = 1).
double interval_strain(const Result &r) { return 100.0 * r.summary.at("time_step").get<double>(); }

} // namespace

// Strain reversals: each turn within one output interval of its listed strain (by construction
// the fall lands within one step's travel, 2e-6 here; measured 1e-6), each unload at rest within
// 2% of sigma_3 of q = 0 (measured 0.3 and 0.2 kPa: the approach stops within 0.5% of its range
// and the averages' lag is corrected, so the remainder is the specimen's relaxation at rest);
// the segment column counts the five segments in order.
TEST(LoadingPrograms, ReversalsTurnAtTheListedStrains) {
  const Result r = run_program({"Loading/Program=reversals", "Loading/Reversals/Points=0.004, 0.008",
                                "Loading/Reversals/Unload to=deviator fraction",
                                "Loading/Reversals/Unload targets=0", "Loading/Final axial strain=0.012"});
  ASSERT_EQ(r.exit_code, 0) << r.log;
  const nlohmann::json &turns = r.summary.at("turning_points");
  ASSERT_EQ(turns.size(), 4u) << r.summary.dump(2);
  const double tol = interval_strain(r);
  EXPECT_NEAR(turns[0].at("axial_strain").get<double>(), 0.004, tol);
  EXPECT_NEAR(turns[2].at("axial_strain").get<double>(), 0.008, tol);
  for (const int k : {1, 3}) {
    EXPECT_NEAR(turns[k].at("deviator").get<double>(), 0.0, 0.02 * 80e3) << turns[k].dump();
    EXPECT_LT(turns[k].at("axial_strain").get<double>(), turns[k - 1].at("axial_strain").get<double>());
  }
  double segment = 1.0, max_strain_1 = 0.0;
  for (const Row &row : r.shear) {
    EXPECT_GE(value(row, "segment"), segment);
    segment = value(row, "segment");
    if (segment == 1.0)
      max_strain_1 = std::max(max_strain_1, value(row, "axial_strain"));
  }
  EXPECT_EQ(segment, 5.0);
  EXPECT_NEAR(max_strain_1, 0.004, tol); // the history's rows see the turn where it is listed
  EXPECT_NEAR(value(r.shear.back(), "axial_strain"), 0.012, tol);
  EXPECT_EQ(r.summary.at("loading_program"), "reversals");
}

// Stress-ratio reversals and fractional unloads: each turn at rest within 1% of its ratio
// (measured 0.2%), each unload within 4% of half the q reached (measured 2.3%: the unload's
// tangent softens as it goes, and the approach steers by it).
TEST(LoadingPrograms, ReversalsTurnAtTheListedStressRatios) {
  const Result r =
      run_program({"Loading/Program=reversals", "Loading/Reversals/Reverse at=stress ratio",
                   "Loading/Reversals/Points=1.2, 1.3", "Loading/Reversals/Unload to=deviator fraction",
                   "Loading/Reversals/Unload targets=0.5", "Loading/Final axial strain=0.01"});
  ASSERT_EQ(r.exit_code, 0) << r.log;
  const nlohmann::json &turns = r.summary.at("turning_points");
  ASSERT_EQ(turns.size(), 4u) << r.summary.dump(2);
  EXPECT_NEAR(turns[0].at("stress_ratio").get<double>(), 1.2, 0.012);
  EXPECT_NEAR(turns[2].at("stress_ratio").get<double>(), 1.3, 0.013);
  for (const int k : {1, 3}) {
    const double half = 0.5 * turns[k - 1].at("deviator").get<double>();
    EXPECT_NEAR(turns[k].at("deviator").get<double>(), half, 0.04 * half) << turns[k].dump();
  }
}

// Strain cycles: every turn within 1% of the amplitude of its bound (by construction within one
// step's travel, 2e-6 of 1e-3; measured 1e-6), five cycles, eleven turns.
TEST(LoadingPrograms, CyclicStrainAmplitudesHoldOverEveryCycle) {
  const Result r = run_program({"Loading/Program=cyclic", "Loading/Cyclic/Mean=0.003",
                                "Loading/Cyclic/Amplitude=0.001", "Loading/Cyclic/Cycles=5"});
  ASSERT_EQ(r.exit_code, 0) << r.log;
  const nlohmann::json &turns = r.summary.at("turning_points");
  ASSERT_EQ(turns.size(), 10u) << r.summary.dump(2); // the last turn is the test's end
  for (std::size_t k = 0; k < turns.size(); ++k)
    EXPECT_NEAR(turns[k].at("axial_strain").get<double>(), k % 2 == 0 ? 0.004 : 0.002, 0.01 * 0.001) << k;
  EXPECT_NEAR(value(r.shear.back(), "axial_strain"), 0.004, 0.01 * 0.001);
}

// Deviator cycles, one-way and two-way (into extension, sigma_a < sigma_r): every turn at rest
// within 1% of the amplitude of its bound, and every half cycle's amplitude (q_upper - q_lower)
// / 2 within 1% of the target (measured within 0.4%: the turns settle within 0.25% of the range
// at rest, nudged where the specimen relaxed when the platen stopped, by up to 1.6% otherwise).
TEST(LoadingPrograms, CyclicDeviatorAmplitudesHoldOverEveryCycle) {
  for (const auto &[mean, mode] : {std::pair<double, const char *>{10e3, "one-way"}, {2e3, "two-way"}}) {
    const double amplitude = 8e3;
    const Result r = run_program({"Loading/Program=cyclic", "Loading/Cyclic/Control=deviator",
                                  "Loading/Cyclic/Mean=" + std::to_string(mean),
                                  "Loading/Cyclic/Amplitude=" + std::to_string(amplitude),
                                  "Loading/Cyclic/Cycles=3", std::string("Loading/Cyclic/Mode=") + mode});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const nlohmann::json &turns = r.summary.at("turning_points");
    ASSERT_EQ(turns.size(), 7u) << r.summary.dump(2);
    for (std::size_t k = 0; k < turns.size(); ++k) {
      const double q = turns[k].at("deviator").get<double>(),
                   bound = k % 2 == 0 ? mean + amplitude : mean - amplitude;
      EXPECT_NEAR(q, bound, 0.01 * amplitude) << mode << " turn " << k;
      if (k > 0) {
        EXPECT_NEAR(0.5 * std::abs(q - turns[k - 1].at("deviator").get<double>()), amplitude,
                    0.01 * amplitude)
            << mode << " half cycle " << k;
      }
    }
  }
}

// An isotropic unload-reload loop: every hold at rest with sigma_a and sigma_r within the
// consolidation tolerance (2% in the tiny case) of its pressure; the unload swells the specimen
// and the reload brings it back to within half the swelling of where it was (measured 6%: the
// loop of a dense packing far below its yield is mostly elastic).
TEST(LoadingPrograms, IsotropicLoopReturnsToItsPressure) {
  const Result r =
      run_program({"Loading/Program=isotropic", "Loading/Isotropic/Pressures=160e3, 80e3, 160e3"});
  ASSERT_EQ(r.exit_code, 0) << r.log;
  const nlohmann::json &turns = r.summary.at("turning_points");
  ASSERT_EQ(turns.size(), 3u) << r.summary.dump(2);
  const double pressures[] = {160e3, 80e3, 160e3};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(turns[k].at("sigma_axial").get<double>(), pressures[k], 0.02 * pressures[k]) << k;
    EXPECT_NEAR(turns[k].at("sigma_radial").get<double>(), pressures[k], 0.02 * pressures[k]) << k;
  }
  const double first = turns[0].at("axial_strain").get<double>(),
               unloaded = turns[1].at("axial_strain").get<double>(),
               again = turns[2].at("axial_strain").get<double>();
  EXPECT_GT(first, unloaded);                                   // the unload swells the specimen
  EXPECT_LT(std::abs(again - first), 0.5 * (first - unloaded)); // a loop mostly elastic (measured 6%)
  EXPECT_EQ(r.shear.front().at("stage"), "isotropic");
}

// Bad programs stop with exit code 2 before any work (no output folder), naming the entry.
TEST(LoadingPrograms, BadProgramsAreRefusedNamingTheEntry) {
  const struct {
    std::vector<std::string> sets;
    const char *entry;
  } cases[] = {
      {{"Loading/Program=reversals", "Loading/Reversals/Points="}, "Points"},
      {{"Loading/Program=reversals", "Loading/Reversals/Points=0.008, 0.004"}, "Loading/Reversals/Points"},
      {{"Loading/Program=reversals", "Loading/Reversals/Points=0.004, 0.03"}, "Loading/Reversals/Points"},
      {{"Loading/Program=reversals", "Loading/Reversals/Unload targets=0, 0, 0, 0"},
       "Loading/Reversals/Unload targets"},
      {{"Loading/Program=cyclic", "Loading/Cyclic/Mean=0.002", "Loading/Cyclic/Amplitude=0.003"},
       "Loading/Cyclic/Amplitude"},
      {{"Loading/Program=cyclic", "Loading/Cyclic/Cycles=0"}, "Cycles"},
      {{"Loading/Program=isotropic", "Loading/Isotropic/Pressures=160e3, 0"}, "Loading/Isotropic/Pressures"},
      {{"Loading/Program=isotropic", "Lateral boundary/Type=fixed cylinder"}, "Loading/Program"},
  };
  for (const auto &c : cases) {
    const Result r = run_program(c.sets);
    EXPECT_EQ(r.exit_code, 2) << c.sets.back() << "\n" << r.log;
    EXPECT_NE(r.log.find(c.entry), std::string::npos) << r.log;
    EXPECT_FALSE(fs::exists(work_dir() / "out")) << c.sets.back();
  }
  // In a file: the message names the file and the line.
  const std::string prm =
      write_file("bad.prm", std::string(tiny_case) + "subsection Loading\n  set Program = cyclic\n"
                                                     "  subsection Cyclic\n    set Cycles = 0\n  end\nend\n");
  std::string log;
  EXPECT_EQ(run_triaxial("run " + prm + " --output " + (work_dir() / "out").string(), log), 2) << log;
  EXPECT_NE(log.find("bad.prm"), std::string::npos) << log;
  EXPECT_NE(log.find("Cycles"), std::string::npos) << log;
}
