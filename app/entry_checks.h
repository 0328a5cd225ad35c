#pragma once
// The checks of single entries that deal.II's patterns cannot express.  Patterns::Double(lo, hi)
// includes lo, but zero is meaningless for a radius, a density, a stiffness, a strain rate (a
// shear that never ends), a servo gain (a wall that never moves) or a restitution (calibrated
// damping that diverges); left to the DEM, such a value was refused much later under an
// internal name.  File names: Particles/File must name a packing format, Output/Final packing
// a file of the output folder that is none of the program's other outputs.
#include "triaxial_parameters.h"

#include <string>
#include <vector>

namespace app {

/// The outputs the program writes beside Output/Final packing, in the output folder.
constexpr const char *history_file = "history.csv";
/// The membrane's snapshots (numbered) and their time series for ParaView.
constexpr const char *membrane_snapshot_files = "membrane_*.vtu";
constexpr const char *membrane_series_file = "membrane.pvd";
constexpr const char *summary_file = "summary.json";
/// The run's effective parameters (TriaxialParameters::effective).
constexpr const char *parameters_file = "parameters.prm";

/// The program's outputs beside Output/Final packing in the output folder ("prefix*suffix": a
/// numbered series): what --overwrite removes, and what the final packing may not be called.
std::vector<std::string> program_outputs();

/// Throws EntryError naming the first "Section/Entry" out of its range.
void check_entries(const TriaxialParameters &prm);

} // namespace app
