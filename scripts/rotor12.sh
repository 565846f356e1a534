#!/usr/bin/env bash
# The main job: build bladerow (Release) and run the NASA Rotor 12 example set of the paper
# (Kaza & Kielb 1981, table 1) into out/rotor12/. Run after scripts/setup-debian.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/rotor12}

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target bladerow_cli >/dev/null
bin=build/apps/bladerow

tmp=$(mktemp -d "${out%/*}.tmp.XXXXXX" 2>/dev/null || mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Aerodynamic coefficients of every interblade phase angle (fig. 4's k = 0.642, fig. 13's k = 1.2).
"$bin" aero --gap-chord 0.534 --stagger 55.6 --k 0.642 --blades 56 --axis 0 >"$tmp/aero_k0.642.csv"
"$bin" aero --gap-chord 0.534 --stagger 55.6 --k 1.2 --blades 56 --axis 0 >"$tmp/aero_k1.2.csv"

mkdir -p "$(dirname "$out")"
rm -rf "$out"
mv "$tmp" "$out"
trap - EXIT
echo "Rotor 12 results in $out:"
ls -1 "$out"
