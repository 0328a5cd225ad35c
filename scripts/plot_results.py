#!/usr/bin/python3
"""The plots of a `triaxial run` folder, made by the program at the end of a run (and runnable by
hand on any output folder):

  plot_results.py DIR

  DIR/stress_strain.png  the loading: sigma_1/sigma_3 (an isotropic path: the mean stress) and
                         the volumetric strain against the axial strain, the rows in their
                         order, so that unload-reload loops and cycles show as loops; the
                         consolidation's end as a point, turning points marked
  DIR/profiles.png       along the height, at the consolidated state, the peak and the end:
                         porosity, coordination number, sigma_zz and sigma_rr (Love-Weber),
                         mean particle rotation and the membrane's radial displacement

Each PNG is written to a temporary name and renamed into place.  Needs Debian's
python3-matplotlib; exits with 77 (skipped) and says so where it is missing, 0 when done.
"""
import csv
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("plots skipped: python3-matplotlib is not installed")
    sys.exit(77)

folder = sys.argv[1]


def read(name):
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def number(row, key):
    text = row.get(key, "")
    return float(text) if text not in ("", None) else float("nan")


def save(figure, name):
    path = os.path.join(folder, name)
    temporary = path + ".tmp%d" % os.getpid()
    figure.savefig(temporary, format="png", dpi=120)
    plt.close(figure)
    os.replace(temporary, path)
    return name


history = read("history.csv")
loading = [r for r in history if r["stage"] in ("shear", "isotropic")]
made = []
if loading:
    isotropic = loading[0]["stage"] == "isotropic"
    strain = [100.0 * number(r, "axial_strain") for r in loading]
    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 7))
    if isotropic:
        top.plot([100.0 * number(r, "volumetric_strain") for r in loading], [number(r, "mean_stress") / 1e3 for r in loading], lw=1)
        top.set_xlabel("volumetric strain (%)")
        top.set_ylabel("mean stress p (kPa)")
        bottom.plot(strain, [100.0 * number(r, "volumetric_strain") for r in loading], lw=1)
    else:
        top.plot(strain, [number(r, "stress_ratio") for r in loading], lw=1)
        top.set_ylabel("$\\sigma_1 / \\sigma_3$")
        bottom.plot(strain, [100.0 * number(r, "volumetric_strain") for r in loading], lw=1)
    turns = []
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            turns = json.load(f).get("turning_points") or []
    except (OSError, ValueError):
        pass
    if turns and not isotropic:
        top.plot([100.0 * t["axial_strain"] for t in turns], [t["stress_ratio"] for t in turns], "o", ms=3,
                 label="turning points")
        top.legend()
    bottom.set_xlabel("axial strain (%)")
    bottom.set_ylabel("volumetric strain (%)\n(compression positive)")
    for axis in (top, bottom):
        axis.grid(alpha=0.3)
    top.set_title(os.path.basename(os.path.abspath(folder)))
    figure.tight_layout()
    made.append(save(figure, "stress_strain.png"))

profiles = [r for r in read("profiles.csv") if r["direction"] == "height"]
if profiles:
    rows = sorted({int(r["history_row"]) for r in profiles})
    consolidated = [k for k in rows if history and history[k]["stage"] == "consolidation"]
    chosen = {}
    if consolidated:
        chosen["consolidated"] = consolidated[-1]
    shear = [k for k in rows if history and history[k]["stage"] == "shear"]
    if shear:
        peak = max(shear, key=lambda k: number(history[k], "stress_ratio"))
        chosen["peak (%.1f%%)" % (100.0 * number(history[peak], "axial_strain"))] = peak
    chosen["end (%.1f%%)" % (100.0 * number(history[rows[-1]], "axial_strain")) if history else "end"] = rows[-1]
    panels = [("porosity", "porosity", 1.0), ("coordination_number", "coordination number", 1.0),
              ("sigma_zz", "$\\sigma_{zz}$ (kPa)", 1e-3), ("sigma_rr", "$\\sigma_{rr}$ (kPa)", 1e-3),
              ("mean_rotation", "mean rotation (rad)", 1.0), ("membrane_radial_displacement", "membrane $u_r$ (mm)", 1e3)]
    figure, axes = plt.subplots(1, len(panels), sharey=True, figsize=(15, 5))
    for label, k in chosen.items():
        bins = [r for r in profiles if int(r["history_row"]) == k]
        z = [500.0 * (number(r, "low") + number(r, "high")) for r in bins]
        for axis, (key, title, scale) in zip(axes, panels):
            axis.plot([scale * number(r, key) for r in bins], z, "o-", ms=3, label=label)
    for axis, (key, title, scale) in zip(axes, panels):
        axis.set_xlabel(title)
        axis.grid(alpha=0.3)
    axes[0].set_ylabel("height (mm)")
    axes[0].legend(fontsize=8)
    figure.tight_layout()
    made.append(save(figure, "profiles.png"))

print("plots: " + (", ".join(made) if made else "none (no loading rows or profiles)"))
