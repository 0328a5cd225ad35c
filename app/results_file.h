#pragma once
// results.h5 + results.xdmf: the run's snapshots and its history for h5py and ParaView.
//
// Every file is written whole and atomically (dem::write_atomically), so that a run killed at
// any moment leaves each of them readable, as it was after the last snapshot:
//   results_NNNNN.h5  one snapshot, written once:
//       /particles/{id, position, radius, velocity, spin, force}
//       /contacts/{ids, surface, point, normal, normal_force, tangential_force, sliding, branch}
//       /membrane/{position, displacement, contact_pressure, quads, stretch_1, stretch_2}
//       (membrane runs), /profiles/{height, radius}/{low, high, volume, particles, porosity,
//       coordination, sigma_zz, sigma_rr, sigma_tt, q, rotation} (and
//       membrane_radial_displacement by height), the meaning of each in snapshot.h and
//       triaxial/profiles.h; the root's attributes: time (s), step, stage, history_row (0-based
//       row of the history table)
//   results.h5        rewritten at each snapshot and at the end (small): /history/<column>
//       (one dataset per column of history.csv, the unit as its attribute `unit`),
//       /snapshots/NNNNN external links to results_NNNNN.h5 (h5py follows them:
//       f["snapshots/00003/particles/position"]), /snapshot_time (s) and /snapshot_row
//   results.xdmf      rewritten at each snapshot: a temporal collection, at each snapshot's
//       time the particles (points; Glyph them as spheres scaled by `radius`), the contact
//       network (a line per contact along its branch) and the membrane (quadrilaterals).
//   profiles.csv      the snapshots' profiles, a row per bin (appended, a snapshot's rows at
//       once, as history.csv's rows are): time, history_row, stage, direction (height or
//       radius), bin, low, high, particles, porosity, coordination_number, sigma_zz, sigma_rr,
//       sigma_tt, q, mean_rotation, membrane_radial_displacement (empty where there is none).
// One growing HDF5 file would be cheaper to append to, but a process killed while HDF5 writes
// its metadata can leave the whole file unreadable; these files cost one rename each.
#include "history_columns.h"
#include "snapshot.h"

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace app {

/// One row of the history table: `stage` and the numbers of the other columns (in
/// history_columns' order; the stage's slot unused).
struct HistoryRow {
  std::string stage;
  std::array<double, n_history_columns> value{};
};

class ResultsFile {
public:
  /// Writes into the folder `dir` (prepared: OutputFolder).
  explicit ResultsFile(std::string dir);
  ~ResultsFile();
  ResultsFile(const ResultsFile &) = delete;
  ResultsFile &operator=(const ResultsFile &) = delete;
  /// Keeps a history row for the table of results.h5.
  void add_row(const HistoryRow &row) { rows_.push_back(row); }
  std::size_t rows() const { return rows_.size(); }
  /// Whether the last snapshot was taken at history row `row`.
  bool has_snapshot_at(std::size_t row) const { return !snapshots_.empty() && snapshots_.back().row == row; }
  /// Writes results_NNNNN.h5, then results.h5 and results.xdmf.
  void write_snapshot(const Snapshot &snapshot);
  /// Writes results.h5 with every row kept (the end of a run, or its interruption).
  void write_table() const;

  /// The file names, for the output folder's list.
  static constexpr const char *table_file = "results.h5";
  static constexpr const char *xdmf_file = "results.xdmf";
  static constexpr const char *snapshot_files = "results_*.h5";
  static constexpr const char *profiles_file = "profiles.csv";

private:
  struct Entry {
    std::string file;
    double time;
    std::size_t row, particles, contacts, nodes, quads;
  };
  void write_xdmf() const;
  void append_profiles(const Snapshot &s);
  std::string dir_;
  std::vector<HistoryRow> rows_;
  std::vector<Entry> snapshots_;
  std::FILE *profiles_ = nullptr; // profiles.csv, once a snapshot has profiles
};

} // namespace app
