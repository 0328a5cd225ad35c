#!/usr/bin/python3
"""Checks the figures of an example's run (CTest example_*): reads DIR/summary.json,
DIR/history.csv and DIR/final_packing.csv and compares them with what the example asks for.
Prints every figure it checks; exits 1 on the first miss, 0 when all hold.

  check_example.py DIR [--turns N] [--strain-turns S,S,...] [--unload-deviator-max Q]
                       [--fractions D:F,D:F,...] [--pressures P,P,...] [--start-within E]

--turns N               summary.json lists N turning points
--strain-turns S,...    turn k at axial strain S_k, each within one output interval's strain
                        (the largest change of axial strain between two loading rows); a '-'
                        skips a turn (one that ends at a stress)
--unload-deviator-max Q the turns 2, 4, 6, ... (the unloads) at |q| <= Q (Pa)
--fractions D:F,...     the final packing holds diameter D (m) in number fraction F, within 0.01
--pressures P,...       turn k at rest at pressure P_k: sigma_axial and sigma_radial within 2%
--start-within E        the first loading row's stress ratio within 1 +- E
Only the Python standard library: the checks run on any machine the suite runs on.
"""
import argparse
import csv
import json
import os
import sys


def numbers(text):
    return [float(x) for x in text.split(",")]


def check(ok, what):
    print(("ok    " if ok else "MISS  ") + what)
    if not ok:
        sys.exit(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dir")
    parser.add_argument("--turns", type=int)
    parser.add_argument("--strain-turns", type=lambda t: [None if x == "-" else float(x) for x in t.split(",")])
    parser.add_argument("--unload-deviator-max", type=float)
    parser.add_argument("--fractions")
    parser.add_argument("--pressures", type=numbers)
    parser.add_argument("--start-within", type=float)
    a = parser.parse_args()

    with open(os.path.join(a.dir, "summary.json")) as f:
        summary = json.load(f)
    check(summary["completed"], "the run completed")
    turns = summary["turning_points"]
    with open(os.path.join(a.dir, "history.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["stage"] in ("shear", "isotropic")]
    check(len(rows) > 1, "%d loading rows in history.csv" % len(rows))

    if a.turns is not None:
        check(len(turns) == a.turns, "%d turning points (asked %d)" % (len(turns), a.turns))
    if a.strain_turns:
        strains = [float(r["axial_strain"]) for r in rows]
        interval = max(abs(q - p) for p, q in zip(strains, strains[1:]))
        for k, target in enumerate(a.strain_turns):
            if target is None:
                continue
            got = turns[k]["axial_strain"]
            check(abs(got - target) <= interval,
                  "turn %d at axial strain %.6f, listed %.6f (one interval: %.2g)" % (k + 1, got, target, interval))
    if a.unload_deviator_max is not None:
        for k in range(1, len(turns), 2):
            q = turns[k]["deviator"]
            check(abs(q) <= a.unload_deviator_max,
                  "unload turn %d at q = %.1f Pa (|q| <= %g)" % (k + 1, q, a.unload_deviator_max))
    if a.fractions:
        with open(os.path.join(a.dir, "final_packing.csv")) as f:
            diameters = [2.0 * float(r["r"]) for r in csv.DictReader(f)]
        for item in a.fractions.split(","):
            d, asked = (float(x) for x in item.split(":"))
            got = sum(1 for x in diameters if abs(x - d) < 1e-9) / len(diameters)
            check(abs(got - asked) <= 0.01, "diameter %g m: number fraction %.4f, asked %.4f" % (d, got, asked))
    if a.pressures:
        check(len(turns) == len(a.pressures), "%d holds (asked %d)" % (len(turns), len(a.pressures)))
        for k, p in enumerate(a.pressures):
            for key in ("sigma_axial", "sigma_radial"):
                got = turns[k][key]
                check(abs(got / p - 1.0) <= 0.02, "hold %d: %s %.0f Pa at %g Pa" % (k + 1, key, got, p))
    if a.start_within is not None:
        ratio = float(rows[0]["stress_ratio"])
        check(abs(ratio - 1.0) <= a.start_within,
              "first loading row's stress ratio %.4f (within 1 +- %g)" % (ratio, a.start_within))


if __name__ == "__main__":
    main()
