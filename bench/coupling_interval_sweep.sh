#!/bin/bash
# The coupling interval sweep: the same membrane triaxial test with the exchange every m DEM
# steps, m = 1 ... 1000 and automatic (0).  Two specimens:
#  * tiny (the default): a small 90 degree wedge, R = 20 mm, H = 40 mm, 3 mm balls,
#    sigma_3 = 80 kPa, sheared at 1/s to 3%;
#  * physical (SPECIMEN=physical): the default example's specimen (examples/wedge_triaxial/
#    physical_specimen.prm, 3,734 balls of 5 mm), prepared once by that example's own
#    preparation (sheared to 0.01% only, its final packing kept), then each m read from that
#    packing, consolidated under the membrane and sheared to 3% (a few minutes per m; m = 1
#    about 6 min).
# Prints, per m: the peak stress ratio, the axial strain and the volumetric strain at the peak,
# the mean stress ratio and the mean sigma_axial (kPa) of the shear rows between 1% and 3%
# (steadier than the peak: the tiny specimen's curve has near-equal maxima), the exchanges and
# the membrane + coupling share of the run time.
# Usage: [SPECIMEN=physical] bench/coupling_interval_sweep.sh [build dir] [m ...]
set -euo pipefail
build=${1:-build}
shift || true
specimen=${SPECIMEN:-tiny}
exe="$build/app/triaxial"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ "$specimen" = physical ]; then
  intervals=${*:-"1 4 0 28 56"}
  here=$(cd "$(dirname "$0")/.." && pwd)
  "$exe" run "$here/examples/wedge_triaxial/physical_specimen.prm" --output "$work/prepared" \
    --set "Loading/Final axial strain=0.0001" > "$work/log_prepared" 2>&1
  cp "$here/examples/wedge_triaxial/physical_specimen.prm" "$work/case.prm"
  runs=(--set "Particles/Source=file" --set "Particles/File=$work/prepared/final_packing.csv"
        --set "Preparation/Method=none" --set "Loading/Final axial strain=0.03" --set "Output/Membrane snapshot rows=0")
else
  intervals=${*:-"1 4 16 0 64 256 1000"}
  runs=()
cat > "$work/case.prm" <<'PRM'
subsection Geometry
  set Radius = 0.02
  set Height = 0.04
  set Number of sectors = 4
end
subsection Particles
  set Young's modulus = 5e9
  set Diameters = 3e-3
  set Porosity = 0.44
end
subsection Loading
  set Confining stress = 80e3
  set Consolidation tolerance = 0.02
  set Consolidation window = 1000
  set Consolidation maximum steps = 200000
  set Servo speed = 0.05
  set Strain rate = 1
  set Final axial strain = 0.03
end
subsection Output
  set Interval = 200
  set Membrane snapshot rows = 0
end
subsection Membrane
  subsection Newton
    set Relative tolerance = 1e-6
  end
end
PRM
fi
printf "%10s %10s %12s %12s %10s %12s %10s %14s %8s\n" "interval" "peak" "eps_a(peak)" "eps_v(peak)" "mean(1-3%)" "sigma_a(kPa)" "exchanges" "membrane+coupl" "exit"
for m in $intervals; do
  out="$work/m$m"
  set +e
  "$exe" run "$work/case.prm" --output "$out" "${runs[@]}" --set "Coupling/Interval=$m" > "$work/log$m" 2>&1
  rc=$?
  set -e
  if [ $rc -ne 0 ]; then
    printf "%10s %10s %12s %12s %10s %12s %10s %14s %8s  %s\n" "$m" "-" "-" "-" "-" "-" "-" "-" "$rc" "$(tail -n 1 "$work/log$m" | cut -c1-120)"
    continue
  fi
  peak=$(grep -o '"peak_stress_ratio": [^,]*' "$out/summary.json" | cut -d' ' -f2)
  at=$(grep -o '"axial_strain_at_peak": [^,]*' "$out/summary.json" | cut -d' ' -f2)
  used=$(grep -o '"interval_steps": [^,]*' "$out/summary.json" | cut -d' ' -f2)
  exchanges=$(grep -o '"exchanges": [^,]*' "$out/summary.json" | cut -d' ' -f2)
  # The volumetric strain of the shear row at the peak's axial strain.
  ev=$(awk -F, -v a="$at" '$2 == "shear" { d = $3 - a; if (d < 0) d = -d; if (best == "" || d < best) { best = d; v = $4 } }
                          END { print v }' "$out/history.csv")
  # The means of the stress ratio (column 8) and of sigma_axial (column 5, Pa) over 1-3%.
  mean_of() {
    awk -F, -v c="$1" -v f="$2" '$2 == "shear" && $3 >= 0.01 && $3 <= 0.03 { s += $c; n++ }
                                 END { if (n) printf "%.4f", s / n / f; else print "nan" }' "$out/history.csv"
  }
  mean=$(mean_of 8 1)
  sigma=$(mean_of 5 1000)
  share=$(grep -o 'membrane and coupling: [0-9.]*%' "$work/log$m" | cut -d' ' -f4)
  label=$m
  [ "$m" = 0 ] && label="auto($used)"
  printf "%10s %10.4f %12.5f %12.6f %10s %12s %10s %14s %8s\n" "$label" "$peak" "$at" "${ev:-nan}" "$mean" "$sigma" "$exchanges" "$share" "$rc"
done
