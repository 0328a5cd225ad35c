#!/usr/bin/python3
"""Checks a `triaxial run` folder's results.h5 and its snapshots against the run's other outputs
and an independent computation, with h5py (Debian: python3-h5py).

  check_results_h5.py DIR

- /history: every column of history.csv, in its order, with its unit; each value printed with
  the CSV's own format gives the CSV's text exactly (the CSV is the table rounded, nothing else).
- /snapshots: one per snapshot file, each at the time of its history row.
- The last snapshot is the final state: its particles are final_packing.csv's, bit for bit.
- Love-Weber: each snapshot's contacts (branch and force) give the history row's lw_axial and
  lw_lateral, sigma = sum_c l_c (x) f_c / V with V from the row's porosity; within 1e-7 relative
  (the CSV's 9 digits; measured 1e-11 on the tiny specimen).  A wrong branch (a contact's
  image not turned, a wall contact's arm) or a missing contact kind moves them by percent.
- The profiles (/profiles/height and /radius) add up to the whole: their particles to N, their
  solid volumes sum (1 - porosity) V_bin to the spheres' volume (1e-9 relative: each sphere
  is split exactly among its bins), sum sigma_zz V_bin to the history's lw_axial V and
  sum coordination x particles to twice the particle contacts; and profiles.csv holds the same
  numbers.  A particle or a contact dropped at a bin's edge breaks them.
- The membrane: its nodes' contact pressure, averaged over the middle half of the height, is
  within 3% of the row's sigma_radial (measured 0.3-0.8% on the tiny specimen: the two average
  different steps and directions); the old output (0 everywhere), a sign or an area twice off
  lie far outside.
Exit 0 when all hold, 1 with the reasons otherwise, 77 (skipped) without h5py.
"""
import csv
import glob
import json
import math
import os
import sys

try:
    import h5py
    import numpy as np
except ImportError:
    print("check_results_h5.py: h5py or numpy is not installed (Debian: python3-h5py): skipped")
    sys.exit(77)

from results_checks import Checks, middle_mean

folder = sys.argv[1]
check = Checks("check_results_h5.py")


with open(os.path.join(folder, "history.csv")) as f:
    reader = csv.reader(f)
    header = next(reader)
    rows = list(reader)
# The CSV's formats, as the program prints them (app/history_columns.h).
formats = {"coordination_number": "%.6g", "unbalanced_force_ratio": "%.6g", "inertial_number": "%.6g",
           "segment": "%.0f", "energy_balance_error": "%.3g"}
table = h5py.File(os.path.join(folder, "results.h5"), "r")
history = table["history"]
check(sorted(history.keys()) == sorted(header), "history columns %s differ from the CSV's %s" % (sorted(history.keys()), header))
for c, name in enumerate(header):
    data = history[name][:]
    check(len(data) == len(rows), "%s: %d values for %d rows" % (name, len(data), len(rows)))
    if name == "stage":
        texts = [s.decode() for s in data]
    else:
        check("unit" in history[name].attrs, "%s has no unit" % name)
        texts = [formats.get(name, "%.9g") % v for v in data]
    for r, text in enumerate(texts[: len(rows)]):
        if text != rows[r][c]:
            check(False, "%s row %d: results.h5 %s, history.csv %s" % (name, r, text, rows[r][c]))
            break
check(history["sigma_axial"].attrs["unit"] == "Pa", "sigma_axial's unit is not Pa")

with open(os.path.join(folder, "profiles.csv")) as f:
    profile_csv = list(csv.DictReader(f))
snapshot_files = sorted(glob.glob(os.path.join(folder, "results_*.h5")))
names = sorted(table["snapshots"].keys())
check(len(names) == len(snapshot_files) and len(names) >= 2,
      "%d snapshots listed, %d files" % (len(names), len(snapshot_files)))
column = {name: c for c, name in enumerate(header)}
pressure_ratios = []
for name in names:
    s = table["snapshots/" + name]
    row = rows[int(s.attrs["history_row"])]
    check("%.9g" % s.attrs["time"] == row[column["time"]], "snapshot %s at t = %r, its row at %s" % (name, s.attrs["time"], row[column["time"]]))
    c = s["contacts"]
    branch = c["branch"][:].reshape(-1, 2, 3)
    l = branch[:, 0] - branch[:, 1]
    force = c["normal_force"][:] + c["tangential_force"][:]
    radius = s["particles/radius"][:]
    volume = np.sum(4.0 / 3.0 * math.pi * radius ** 3) / (1.0 - float(row[column["porosity"]]))
    axial = np.sum(l[:, 2] * force[:, 2]) / volume
    lateral = np.sum(l[:, 0] * force[:, 0] + l[:, 1] * force[:, 1]) / (2.0 * volume)
    for value, key in ((axial, "lw_axial"), (lateral, "lw_lateral")):
        reference = float(row[column[key]])
        check(abs(value / reference - 1.0) < 1e-7, "snapshot %s: %s from its contacts %.9g, history %.9g" % (name, key, value, reference))
    check(set(np.unique(c["surface"][:])) <= {-1, 0, 1, 2}, "snapshot %s: unknown surface index" % name)
    solid = np.sum(4.0 / 3.0 * math.pi * radius ** 3)
    pairs = np.count_nonzero(c["surface"][:] == -1)
    for direction in ("height", "radius"):
        p = s["profiles/" + direction]
        check(p["particles"][:].sum() == len(radius), "snapshot %s: the %s profile holds %d particles of %d" % (name, direction, p["particles"][:].sum(), len(radius)))
        bins_solid = np.sum((1.0 - p["porosity"][:]) * p["volume"][:])
        check(abs(bins_solid / solid - 1.0) < 1e-9, "snapshot %s: the %s profile's solid volume %.12g, the spheres' %.12g" % (name, direction, bins_solid, solid))
        zz = np.sum(p["sigma_zz"][:] * p["volume"][:]) / volume
        check(abs(zz / float(row[column["lw_axial"]]) - 1.0) < 1e-7, "snapshot %s: the %s profile's sigma_zz adds up to %.9g, lw_axial %s" % (name, direction, zz, row[column["lw_axial"]]))
        touching = np.nansum(p["coordination"][:] * p["particles"][:])
        check(abs(touching - 2 * pairs) < 1e-6 * max(1, pairs), "snapshot %s: the %s profile counts %g contact ends of %d" % (name, direction, touching, 2 * pairs))
        profile_rows = [r for r in profile_csv if r["history_row"] == str(int(s.attrs["history_row"])) and r["direction"] == direction]
        check(len(profile_rows) == len(p["porosity"]) and all("%.9g" % p["porosity"][b] == r["porosity"] for b, r in enumerate(profile_rows)),
              "snapshot %s: profiles.csv's %s rows differ from results" % (name, direction))
    if "membrane" in s:
        m = s["membrane"]
        ratio = middle_mean(m["contact_pressure"][:], m["position"][:, 2]) / float(row[column["sigma_radial"]])
        pressure_ratios.append(ratio)
        check(abs(ratio - 1.0) < 0.03, "snapshot %s: the membrane's contact pressure / sigma_radial = %.4f" % (name, ratio))

last = table["snapshots/" + names[-1]]
with open(os.path.join(folder, "summary.json")) as f:
    summary = json.load(f)
packing = os.path.join(folder, "final_packing.csv")
if os.path.exists(packing):
    with open(packing) as f:
        data = list(csv.DictReader(f))
    position = last["particles/position"][:]
    same = len(data) == len(position) and all(
        float(p["x"]) == position[i, 0] and float(p["y"]) == position[i, 1] and float(p["z"]) == position[i, 2]
        and float(p["r"]) == last["particles/radius"][i] for i, p in enumerate(data))
    check(same, "the last snapshot's particles are not final_packing.csv's")
check(len(last["particles/id"]) == summary["n_particles"], "the last snapshot holds %d particles, the run %d" % (len(last["particles/id"]), summary["n_particles"]))

check.report("%d rows, %d snapshots, %d contacts in the last; membrane contact pressure / sigma_radial %s"
             % (len(rows), len(names), len(last["contacts/surface"]), ", ".join("%.4f" % r for r in pressure_ratios)))
