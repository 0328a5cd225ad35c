// triaxial: the command line of the DEM triaxial test on the periodic wedge.
//   triaxial run CASE.prm [--output DIR] [--set "Section/Entry=value"]...
//   triaxial print-parameters | --help | --version
// Exit codes: 0 success, 1 other failure (I/O, consolidation not reached), 2 bad input
// (command line, parameter file, packing file), 3 numerical instability.
#include "triaxial_parameters.h"
#include "triaxial_test.h"
#include "version.h"

#include "dem/error.h"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char *const usage = "usage:\n"
                          "  triaxial run CASE.prm [--output DIR] [--set \"Section/Entry=value\"]...\n"
                          "  triaxial print-parameters   every parameter with its default, range and documentation\n"
                          "  triaxial --help | --version\n"
                          "Outputs in DIR (default ./output): history.csv, summary.json, the final packing.\n"
                          "Exit codes: 0 success, 1 failure, 2 bad input, 3 numerical instability.\n";

int run(int argc, char **argv) {
  if (argc < 3) {
    std::fprintf(stderr, "triaxial run: missing CASE.prm\n%s", usage);
    return 2;
  }
  const std::string file = argv[2];
  std::string output = "output";
  std::vector<std::string> overrides;
  for (int a = 3; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--output") && a + 1 < argc) {
      output = argv[++a];
    } else if (!std::strcmp(argv[a], "--set") && a + 1 < argc) {
      overrides.emplace_back(argv[++a]);
    } else {
      std::fprintf(stderr, "triaxial run: unknown or incomplete option '%s'\n%s", argv[a], usage);
      return 2;
    }
  }
  // Everything is parsed and validated before any work starts.
  const app::TriaxialParameters prm = app::read_parameters(file, overrides);
  app::TriaxialTest(prm, output).run();
  return 0;
}

} // namespace

int main(int argc, char **argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if (command == "--help" || command == "-h") {
      std::fputs(usage, stdout);
      return 0;
    }
    if (command == "--version") {
      std::printf("triaxial %s\n", app::version);
      return 0;
    }
    if (command == "print-parameters") {
      app::print_parameters(std::cout);
      return 0;
    }
    if (command == "run")
      return run(argc, argv);
    std::fprintf(stderr, "triaxial: unknown command '%s'\n%s", command.c_str(), usage);
    return 2;
  } catch (const dem::InputError &e) {
    std::fprintf(stderr, "triaxial: input error: %s\n", e.what());
    return 2;
  } catch (const dem::NumericalInstability &e) {
    std::fprintf(stderr, "triaxial: numerical instability: %s\n", e.what());
    return 3;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "triaxial: error: %s\n", e.what());
    return 1;
  }
}
