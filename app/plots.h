#pragma once
// The plots of a run (stress_strain.png, profiles.png), made at its end by the project's
// scripts/plot_results.py under Debian's Python (/usr/bin/python3, with python3-matplotlib):
// another python3 without Debian's packages may come first on the PATH.  A missing
// interpreter, script or matplotlib skips the plots with a message; a failing script is a
// warning: the run's results stand without them.
#include <string>

namespace app {

/// The plot files, for the output folder's list.
constexpr const char *plot_files[] = {"stress_strain.png", "profiles.png"};

/// Runs the plot script on the output folder `dir`, its output on stdout.
void make_plots(const std::string &dir);

} // namespace app
