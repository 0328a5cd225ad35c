// triaxial: the command line of the DEM triaxial test on the periodic wedge.
//   triaxial run CASE.prm [--output DIR] [--overwrite] [--quiet] [--set "Section/Entry=value"]...
//   triaxial print-parameters | --help | --version
// Exit codes: 0 success, 1 other failure (I/O, consolidation not reached), 2 bad input
// (command line, parameter file, packing file, output folder), 3 numerical instability,
// 130 / 143 interrupted by SIGINT / SIGTERM (128 + the signal; the state reached is written,
// summary.json marked "interrupted": true).
// Every input is checked before any work: the parameters, the output folder, a packing file.
// stdout is line buffered, so that progress reaches a log file (or a pipe) line by line and
// survives a killed run.  `run` re-executes itself once with a bounded OpenMP spin
// (GOMP_SPINCOUNT) unless the user set the OpenMP wait (thread_limit.h).
#include "entry_checks.h"
#include "interrupt.h"
#include "output_folder.h"
#include "thread_limit.h"
#include "triaxial_parameters.h"
#include "triaxial_run.h"
#include "version.h"

#include "common/error.h"

#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char *const usage =
    "usage:\n"
    "  triaxial run CASE.prm [--output DIR] [--overwrite] [--quiet] [--set \"Section/Entry=value\"]...\n"
    "  triaxial print-parameters   every parameter with its default, range and documentation\n"
    "  triaxial --help | --version\n"
    "Outputs in DIR (default ./output): parameters.prm, history.csv, summary.json, the final\n"
    "packing, results.h5 + results.xdmf (snapshots of particles, contacts, membrane),\n"
    "profiles.csv, the plots.  A DIR that is not empty is refused unless --overwrite is given,\n"
    "which first removes exactly those files of an earlier run.\n"
    "Progress: on a terminal a line per stage updated in place, in a log a line every\n"
    "Output/Progress interval seconds; --quiet prints none.\n"
    "SIGINT / SIGTERM stop the run after the current history row and write the state reached\n"
    "(summary.json \"interrupted\": true).\n"
    "Exit codes: 0 success, 1 failure, 2 bad input (parameters, packing file, output folder),\n"
    "3 numerical instability, 130 interrupted by SIGINT, 143 by SIGTERM.\n";

int run(int argc, char **argv) {
  if (argc < 3) {
    std::fprintf(stderr, "triaxial run: missing CASE.prm\n%s", usage);
    return 2;
  }
  const std::string file = argv[2];
  std::string output = "output";
  std::vector<std::string> overrides;
  bool overwrite = false;
  app::StageProgress::Mode progress = ::isatty(STDOUT_FILENO) ? app::StageProgress::Mode::terminal
                                                                : app::StageProgress::Mode::log;
  for (int a = 3; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--output") && a + 1 < argc) {
      output = argv[++a];
    } else if (!std::strcmp(argv[a], "--overwrite")) {
      overwrite = true;
    } else if (!std::strcmp(argv[a], "--quiet")) {
      progress = app::StageProgress::Mode::quiet;
    } else if (!std::strcmp(argv[a], "--set") && a + 1 < argc) {
      overrides.emplace_back(argv[++a]);
    } else {
      std::fprintf(stderr, "triaxial run: unknown or incomplete option '%s'\n%s", argv[a], usage);
      return 2;
    }
  }
  // Everything is parsed and validated before any work starts.
  app::TriaxialParameters prm = app::read_parameters(file, overrides);
  prm.numerics.threads = app::capped_threads(prm.numerics.threads, app::available_cores(), std::cerr);
  std::vector<std::string> outputs = app::program_outputs();
  outputs.insert(outputs.begin() + 3, prm.output.final_packing);
  const app::OutputFolder folder(output, outputs, overwrite);
  app::TriaxialRun(prm, folder, progress).run();
  const int signal = app::interrupt_signal();
  return signal != 0 ? app::interrupted_exit_code(signal) : 0;
}

} // namespace

int main(int argc, char **argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "run")
    app::reexec_with_bounded_spin(argv);
  std::setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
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
  } catch (const common::InputError &e) {
    std::fprintf(stderr, "triaxial: input error: %s\n", e.what());
    return 2;
  } catch (const common::NumericalInstability &e) {
    std::fprintf(stderr, "triaxial: numerical instability: %s\n", e.what());
    return 3;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "triaxial: error: %s\n", e.what());
    return 1;
  }
}
