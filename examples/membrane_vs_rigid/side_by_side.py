#!/usr/bin/python3
"""The same specimen under the membrane and in the rigid cylinder, side by side: a table of the
stress ratio sigma_a / sigma_r and the volumetric strain at the same axial strains, the peaks,
the first shear rows, and (where Debian's python3-matplotlib is installed) a plot
MEMBRANE_DIR/../membrane_vs_rigid.png, or --png FILE.

  /usr/bin/python3 side_by_side.py MEMBRANE_DIR RIGID_DIR [--png FILE] [--start-within E]

--start-within E: exit 1 unless the first shear row of each run reads a stress ratio within
1 +- E (the shear starts from the consolidated state, smoothly).
"""
import argparse
import csv
import json
import os
import sys


def shear_rows(directory):
    with open(os.path.join(directory, "history.csv")) as f:
        return [{k: (v if k == "stage" else float(v)) for k, v in r.items()}
                for r in csv.DictReader(f) if r["stage"] == "shear"]


def at_strain(rows, strain, column):
    """The column at the first row past the axial strain (None past the run's end)."""
    for r in rows:
        if r["axial_strain"] >= strain:
            return r[column]
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("membrane")
    parser.add_argument("rigid")
    parser.add_argument("--png")
    parser.add_argument("--start-within", type=float)
    a = parser.parse_args()
    runs = {"membrane": a.membrane, "rigid cylinder": a.rigid}
    rows = {name: shear_rows(d) for name, d in runs.items()}
    summaries = {}
    for name, d in runs.items():
        with open(os.path.join(d, "summary.json")) as f:
            summaries[name] = json.load(f)

    print("%-8s | %-27s | %-27s" % ("eps_a", "membrane: ratio, eps_v", "rigid cylinder: ratio, eps_v"))
    for strain in (0.001, 0.0025, 0.005, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1):
        cells = []
        for name in runs:
            ratio, ev = at_strain(rows[name], strain, "stress_ratio"), at_strain(rows[name], strain, "volumetric_strain")
            cells.append("%8.3f, %+8.3f%%" % (ratio, 100 * ev) if ratio is not None else "-")
        print("%6.2f%%  | %-27s | %-27s" % (100 * strain, cells[0], cells[1]))
    failed = False
    for name in runs:
        s, first = summaries[name], rows[name][0]["stress_ratio"]
        print("%s: peak %.3f at %.2f%%, first shear row %.4f, consolidated porosity %.4f, %d particles" %
              (name, s["peak_stress_ratio"], 100 * s["axial_strain_at_peak"], first, s["consolidated_porosity"],
               s["n_particles"]))
        if a.start_within is not None and abs(first - 1.0) > a.start_within:
            print("MISS  %s: the first shear row reads %.4f, not within 1 +- %g" % (name, first, a.start_within))
            failed = True

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot skipped: python3-matplotlib is not installed (apt-get install python3-matplotlib)")
        return 1 if failed else 0
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 7.2))
    for name, style in zip(runs, ("-", "--")):
        eps = [100 * r["axial_strain"] for r in rows[name]]
        top.plot(eps, [r["stress_ratio"] for r in rows[name]], style, label=name)
        bottom.plot(eps, [100 * r["volumetric_strain"] for r in rows[name]], style, label=name)
    top.set_ylabel("stress ratio sigma_a / sigma_r")
    bottom.set_ylabel("volumetric strain (%, compression > 0)")
    bottom.set_xlabel("axial strain (%)")
    top.legend()
    top.grid(True, alpha=0.3)
    bottom.grid(True, alpha=0.3)
    png = a.png or os.path.join(os.path.dirname(os.path.abspath(a.membrane)), "membrane_vs_rigid.png")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote " + png)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
