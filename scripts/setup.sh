#!/usr/bin/env bash
# One command for the whole set-up on a fresh Debian 12 machine:
#   scripts/setup.sh example          install what is missing, build (Release), run the default
#                                     example: the membrane triaxial test of
#                                     examples/wedge_triaxial/physical_specimen.prm into
#                                     physical_out/ (replaced if there)
#   scripts/setup.sh test [BUILD]     install what is missing, build, run the tests:
#                                       native    (default) build/, Release with -march=native,
#                                                 the whole suite
#                                       portable  build-portable/, Release without -march=native
#                                                 (-DWEDGE_NATIVE=OFF), the whole suite
#                                       sanitize  build-sanitize/, AddressSanitizer + UBSan
#                                                 (-DWEDGE_SANITIZE=ON), the unit tier
# Packages come from Debian's archive only; nothing is downloaded from elsewhere.
set -euo pipefail
cd "$(dirname "$0")/.."

what="${1:-}"
build="${2:-native}"
usage() { echo "usage: scripts/setup.sh example | test [native|portable|sanitize]" >&2; exit 2; }
case "$what" in
  example) [ $# -le 1 ] || usage ;;
  test) case "$build" in native|portable|sanitize) ;; *) usage ;; esac ;;
  *) usage ;;
esac

# python3-h5py, python3-paraview (pvpython) and python3-matplotlib read and plot the outputs: the
# tests that open them with these are skipped where they are missing.
packages=(build-essential cmake pkg-config libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libdeal.ii-dev libsuitesparse-dev libhdf5-dev nlohmann-json3-dev
          python3-h5py python3-matplotlib python3-paraview)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

jobs="$(nproc)"
case "$build" in
  native)   dir=build;          options=() ;;
  portable) dir=build-portable; options=(-DWEDGE_NATIVE=OFF) ;;
  # The sanitizers find what the unit tier exercises; the benchmarks are not needed.
  sanitize) dir=build-sanitize; options=(-DWEDGE_NATIVE=OFF -DWEDGE_SANITIZE=ON -DWEDGE_BUILD_BENCH=OFF) ;;
esac
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "${options[@]}"
cmake --build "$dir" -j"$jobs"

if [ "$what" = example ]; then
  "$dir"/app/triaxial run examples/wedge_triaxial/physical_specimen.prm --output physical_out --overwrite
elif [ "$build" = sanitize ]; then
  # Any report ends the test with a failure; leaks count too.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$dir" --output-on-failure -j"$jobs" -L unit
else
  ctest --test-dir "$dir" --output-on-failure -j"$jobs"
fi
