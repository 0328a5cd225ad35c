#pragma once
// Running the `triaxial` program from a test (TRIAXIAL_EXE): per-test work directories, the
// program's exit code and output, input files, and the tiny wedge case the runs share.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <vector>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace triaxial_cli {

namespace fs = std::filesystem;

// One directory per test: CTest runs the tests in parallel processes, which must not share a
// log or an output directory.
inline fs::path work_dir() {
  const ::testing::TestInfo *t = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / "wedge_triaxial_cli" / t->test_suite_name() / t->name();
  fs::create_directories(d);
  return d;
}

inline std::string read_text(const fs::path &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the program with `args`; returns its exit code and puts stdout + stderr in `output`.
inline int run_triaxial(const std::string &args, std::string &output) {
  const fs::path log = work_dir() / "log.txt";
  const std::string command = std::string(TRIAXIAL_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  output = read_text(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string write_file(const std::string &name, const std::string &text) {
  const fs::path p = work_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

/// history.csv as rows of (column, text); `header` its first line.
inline std::vector<std::map<std::string, std::string>> read_history(const fs::path &path, std::string &header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string n; std::getline(hs, n, ',');)
    names.push_back(n);
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream ls(line);
    std::map<std::string, std::string> row;
    std::string v;
    for (std::size_t c = 0; c < names.size() && std::getline(ls, v, ','); ++c)
      row[names[c]] = v;
    rows.push_back(row);
  }
  return rows;
}

/// The first member `key` (depth first) of a JSON value, or nullptr.
inline const nlohmann::json *find_member(const nlohmann::json &j, const std::string &key) {
  if (!j.is_object())
    return nullptr;
  if (j.contains(key))
    return &j.at(key);
  for (const auto &item : j.items())
    if (const nlohmann::json *found = find_member(item.value(), key))
      return found;
  return nullptr;
}

/// The number `key` (at any depth) of a summary.json text, parsed as JSON: NaN where absent
/// or null.
inline double summary_number(const std::string &json, const std::string &key) {
  const nlohmann::json parsed = nlohmann::json::parse(json);
  const nlohmann::json *value = find_member(parsed, key);
  return value && value->is_number() ? value->get<double>() : std::nan("");
}

// A 90 degree wedge of ~500 spheres of d = 3 mm, soft (E = 5 GPa: a 12x longer time step than
// steel) so that the run takes seconds; no plots (the results' own test makes them).
/// A small DEM-only case: the rigid cylinder as the lateral boundary (a servo at sigma_3).
inline const char *const tiny_case = R"(subsection Geometry
  set Radius = 0.02
  set Height = 0.04
  set Number of sectors = 4
end
subsection Lateral boundary
  set Type = rigid cylinder
end
subsection Particles
  set Young's modulus = 5e9
  set Diameters = 3e-3
  set Porosity = 0.44
end
subsection Loading
  set Confining stress = 80e3
  set Consolidation tolerance = 0.02
  set Consolidation window = 1000
  set Consolidation maximum steps = 200000
  set Servo speed = 0.05
  set Strain rate = 1
  set Final axial strain = 0.02
end
subsection Output
  set Interval = 200
  set Plots = false
end
)";

} // namespace triaxial_cli
