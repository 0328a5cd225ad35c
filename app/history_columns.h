#pragma once
// The columns of history.csv, declared once: their order, units (SI) and printf formats.  The
// CSV header, the history table of results.h5 (each column a dataset with its unit as an
// attribute) and the user guide's table come from here.  `stage` is text; every other column
// is a number.
#include <cstddef>

namespace app {

struct HistoryColumn {
  const char *name;
  const char *unit; ///< SI; "1" for a dimensionless number
  const char *format;
};

inline constexpr HistoryColumn history_columns[] = {
    {"time", "s", "%.9g"},
    {"stage", "", "%s"},
    {"axial_strain", "1", "%.9g"},
    {"volumetric_strain", "1", "%.9g"},
    {"sigma_axial", "Pa", "%.9g"},
    {"sigma_radial", "Pa", "%.9g"},
    {"deviator", "Pa", "%.9g"},
    {"stress_ratio", "1", "%.9g"},
    {"mean_stress", "Pa", "%.9g"},
    {"porosity", "1", "%.9g"},
    {"coordination_number", "1", "%.6g"},
    {"kinetic_energy", "J", "%.9g"},
    {"unbalanced_force_ratio", "1", "%.6g"},
    {"lw_axial", "Pa", "%.9g"},
    {"lw_lateral", "Pa", "%.9g"},
    {"lw_axial_band", "Pa", "%.9g"},
    {"lw_lateral_band", "Pa", "%.9g"},
    {"segment", "1", "%.0f"},
    {"inertial_number", "1", "%.6g"},
    {"energy_balance_error", "1", "%.3g"},
};
inline constexpr std::size_t n_history_columns = sizeof history_columns / sizeof history_columns[0];
/// The index of `stage`, the one text column.
inline constexpr std::size_t stage_column = 1;

} // namespace app
