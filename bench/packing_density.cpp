// The densest porosity the packing generator reaches, seed by seed, for every scene the
// examples, tests and benchmarks generate, against the porosity each of them asks for.
//
// The generator's relaxation converges ever more slowly as the target nears the densest random
// packing of its region (looser along the walls, so a small region's is looser); whether it
// converges within its sweeps at a target close to that limit depends on the packing's own
// trajectory, i.e. on the seed and on the compiler's rounding.  A scene is safe when the
// porosity it asks for lies at least `margin` (0.01) above the densest state reached by the
// worst of the seeds, on every build.
//
// For each scene and seed the targets asked, asked - step, asked - 2 step, ... are generated
// until one fails; the last that succeeded is the densest reached (to within the step).
// Usage: packing_density [--scene NAME] [--seeds N (10)] [--step S (0.005)] [--threads T (1)]
// Prints a table, then one JSON object (the last line of stdout).  Exit code 1 if a scene's
// margin is below 0.01.
#include "dem/packing/packing_generator.h"
#include "dem/packing/packing_region.h"
#include "dem/packing/wedge_region.h"
#include "common/error.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using namespace dem;

namespace {

struct Scene {
  const char *name;
  const char *used_by;
  double asked; // the porosity the scene's user asks for
  std::function<PackingSpec()> spec;
};

PackingSpec wedge(double R, double H, int sectors, SizeDistribution sizes) {
  PackingSpec s;
  s.region = std::make_shared<WedgeRegion>(R, 0.0, H, sectors);
  s.sizes = std::move(sizes);
  return s;
}

PackingSpec box(double wide, double high, SizeDistribution sizes) {
  PackingSpec s;
  s.region = std::make_shared<BoxRegion>(Vec3::Zero(), Vec3(wide, wide, high));
  s.sizes = std::move(sizes);
  return s;
}

// Mould heights: a specimen compacted to a target porosity n_t is generated at n in a mould
// H (1 - n_t) / (1 - n) high (app/specimen_packing.cpp, mould_height).
const std::vector<Scene> &scenes() {
  static const std::vector<Scene> all = {
      {"physical_specimen", "examples/wedge_triaxial/physical_specimen.prm", 0.45,
       [] { return wedge(50.5e-3, 0.2 * (1 - 0.39) / (1 - 0.45), 4, SizeDistribution::by_number({5e-3}, {1.0})); }},
      {"wedge_triaxial", "examples/wedge_triaxial/wedge_triaxial.prm", 0.44,
       [] { return wedge(50.5e-3, 0.1, 4, SizeDistribution::by_number({5e-3}, {1.0})); }},
      {"tiny_case", "tests/app (the tiny case)", 0.44,
       [] { return wedge(20e-3, 40e-3, 4, SizeDistribution::by_number({3e-3}, {1.0})); }},
      {"tiny_case_mould", "tests/app (the tiny case prepared to 0.41)", 0.44,
       [] { return wedge(20e-3, 40e-3 * (1 - 0.41) / (1 - 0.44), 4, SizeDistribution::by_number({3e-3}, {1.0})); }},
      {"replication", "tests/coupling/test_membrane_replication.cpp (seed 4)", 0.42,
       [] { return wedge(21e-3, 30e-3, 4, SizeDistribution::uniform(2.7e-3, 3.3e-3)); }},
      {"small_wedge", "tests/dem (external boundary, wedge replication)", 0.45,
       [] { return wedge(6e-3, 6e-3, 4, SizeDistribution::uniform(0.8e-3, 1.0e-3)); }},
      {"wedge_packing_n8", "tests/dem/test_wedge_packing.cpp (n = 8)", 0.45,
       [] { return wedge(12e-3, 10e-3, 8, SizeDistribution::uniform(1.6e-3, 2.0e-3)); }},
      {"cube_13d", "tests/dem/test_packing.cpp", 0.42,
       [] { return box(13e-3, 13e-3, SizeDistribution::by_number({1e-3}, {1.0})); }},
  };
  return all;
}

struct Options {
  std::string scene;
  int seeds = 10;
  double step = 0.005;
  int threads = 1;
};

[[noreturn]] void usage(const std::string &msg) {
  std::fprintf(stderr,
               "packing_density: %s\nusage: packing_density [--scene NAME] [--seeds N (>= 1)] "
               "[--step S (in (0, 0.05])] [--threads T (>= 1)]\nscenes:",
               msg.c_str());
  for (const Scene &s : scenes())
    std::fprintf(stderr, " %s", s.name);
  std::fprintf(stderr, "\n");
  std::exit(2);
}

Options parse(int argc, char **argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string key = argv[a];
    if (a + 1 >= argc)
      usage("missing value after " + key);
    const std::string value = argv[++a];
    char *end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    const bool number = *end == '\0' && !value.empty();
    if (key == "--scene")
      o.scene = value;
    else if (key == "--seeds" && number && v >= 1)
      o.seeds = static_cast<int>(v);
    else if (key == "--step" && number && v > 0 && v <= 0.05)
      o.step = v;
    else if (key == "--threads" && number && v >= 1)
      o.threads = static_cast<int>(v);
    else
      usage("unknown option or value out of range: " + key + " " + value);
  }
  if (!o.scene.empty() &&
      std::none_of(scenes().begin(), scenes().end(), [&](const Scene &s) { return o.scene == s.name; }))
    usage("no scene " + o.scene);
  return o;
}

/// Whether the scene's packing at porosity n is generated within the generator's sweeps.
bool reaches(const Scene &scene, double n, std::uint64_t seed, int threads, std::size_t &spheres) {
  PackingSpec spec = scene.spec();
  spec.target_porosity = n;
  spec.seed = seed;
  spec.threads = threads;
  try {
    spheres = PackingGenerator(spec).run().radii.size();
    return true;
  } catch (const InputError &) {
    return false;
  }
}

} // namespace

int main(int argc, char **argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // a row as each scene ends
  const Options opt = parse(argc, argv);
  constexpr double margin = 0.01;
  bool all_safe = true;
  std::string json = "{\"margin\": 0.01, \"step\": " + std::to_string(opt.step) + ", \"scenes\": [";
  std::printf("%-18s %6s %8s  %-40s %s\n", "scene", "asked", "spheres", "densest reached, seeds 1..N",
              "worst  margin  seconds");
  bool first = true;
  for (const Scene &scene : scenes()) {
    if (!opt.scene.empty() && opt.scene != scene.name)
      continue;
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<double> densest;
    std::size_t spheres = 0;
    for (int seed = 1; seed <= opt.seeds; ++seed) {
      // The asked porosity itself failing leaves "densest" above it: a negative margin.
      double reached = scene.asked + opt.step;
      std::size_t count = 0;
      for (double n = scene.asked; n > 0.27 && reaches(scene, n, static_cast<std::uint64_t>(seed), opt.threads, count);
           n -= opt.step) {
        if (n == scene.asked)
          spheres = count; // at the asked porosity
        reached = n;
      }
      densest.push_back(reached);
    }
    const double worst = *std::max_element(densest.begin(), densest.end());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool safe = scene.asked - worst >= margin - 1e-12;
    all_safe = all_safe && safe;
    std::string list;
    for (double n : densest)
      list += (list.empty() ? "" : " ") + std::to_string(n).substr(0, 5);
    std::printf("%-18s %6.3f %8zu  %-40s %.3f  %+.3f%s  %.1f\n", scene.name, scene.asked, spheres, list.c_str(),
                worst, scene.asked - worst, safe ? "" : " (below the margin)", seconds);
    json += std::string(first ? "" : ", ") + "{\"name\": \"" + scene.name + "\", \"used_by\": \"" + scene.used_by +
            "\", \"asked\": " + std::to_string(scene.asked) + ", \"worst_densest\": " + std::to_string(worst) +
            ", \"margin\": " + std::to_string(scene.asked - worst) + ", \"densest\": [";
    for (std::size_t k = 0; k < densest.size(); ++k)
      json += (k ? ", " : "") + std::to_string(densest[k]);
    json += "]}";
    first = false;
  }
  std::printf("%s]}\n", json.c_str());
  return all_safe ? 0 : 1;
}
