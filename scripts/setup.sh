#!/usr/bin/env bash
# One command for the whole set-up on a fresh Debian 12 machine:
#   scripts/setup.sh example   install what is missing, build (Release), run the default example:
#                              the membrane triaxial test of examples/wedge_triaxial/physical_specimen.prm
#                              into physical_out/ (replaced if there)
#   scripts/setup.sh test      install what is missing, build (Release), run the whole test suite
# Packages come from Debian's archive only; nothing is downloaded from elsewhere.
set -euo pipefail
cd "$(dirname "$0")/.."

what="${1:-}"
case "$what" in
  example|test) ;;
  *) echo "usage: scripts/setup.sh example|test" >&2; exit 2 ;;
esac

packages=(build-essential cmake pkg-config libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libdeal.ii-dev libsuitesparse-dev libhdf5-dev)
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
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"

if [ "$what" = example ]; then
  build/app/triaxial run examples/wedge_triaxial/physical_specimen.prm --output physical_out --overwrite
else
  ctest --test-dir build --output-on-failure -j"$jobs"
fi
