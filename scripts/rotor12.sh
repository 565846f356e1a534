#!/usr/bin/env bash
# The main job: build bladerow (Release, into build/), run every NASA Rotor 12 case of
# examples/rotor12/ (one per figure of Kaza & Kielb 1981: 4, 5, 6, 8, 9, 10, 11, 12, 13, 14) with
# `bladerow run`, and draw all their figures into one folder:
#   out/rotor12/<case>/      tables + results.json of each case (docs/app.md)
#   out/rotor12/aero/        the cascade coefficients of every interblade phase angle at k = 0.642, 1.2
#   out/rotor12/figures/     every PNG (scripts/plot_results.py, Debian's matplotlib)
# Run after scripts/setup-debian.sh. Usage: bash scripts/rotor12.sh [OUTDIR] (default out/rotor12);
# BLADEROW_BUILD_DIR (default build) and BLADEROW_JOBS (default 2) change the build folder and the parallelism.
# The cases run two at a time (2 cores); the results replace OUTDIR only when all are complete.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/rotor12}
jobs=${BLADEROW_JOBS:-2}
build=${BLADEROW_BUILD_DIR:-build}

echo "rotor12.sh: building $build/apps/bladerow (Release) ..."
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs" --target bladerow_cli >/dev/null
bin=$PWD/$build/apps/bladerow

mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d "$(dirname "$out")/.$(basename "$out").tmp.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

# Aerodynamic coefficients of every interblade phase angle (figs. 4-9: k = 0.642; figs. 13-14: k = 1.2).
mkdir -p "$tmp/aero"
"$bin" aero --gap-chord 0.534 --stagger 55.6 --k 0.642 --blades 56 --axis 0 >"$tmp/aero/aero_k0.642.csv"
"$bin" aero --gap-chord 0.534 --stagger 55.6 --k 1.2 --blades 56 --axis 0 >"$tmp/aero/aero_k1.2.csv"

# Every case, the longest first so that the two workers finish together.
cases=(fig12 fig11 fig06 fig13 fig10 fig14 fig04 fig05 fig08 fig09)
start=$SECONDS
export bin tmp
printf '%s\n' "${cases[@]}" | xargs -P "$jobs" -I{} bash -c \
  '"$bin" run "examples/rotor12/$1.toml" -o "$tmp/$1" --quiet >/dev/null && echo "  $1 done"' _ {}
echo "rotor12.sh: ${#cases[@]} cases in $((SECONDS - start)) s"

dirs=()
for c in "${cases[@]}"; do dirs+=("$tmp/$c"); done
/usr/bin/python3 scripts/plot_results.py "${dirs[@]}" -o "$tmp/figures" >/dev/null

rm -rf "$out"
mv "$tmp" "$out"
trap - EXIT

# The Python module (README "Python"), when CMake found Python's development files and pybind11
# (BLADEROW_BUILD_PYTHON): built and installed where Debian's /usr/bin/python3 imports it, i.e.
# /usr/local/lib/python3.X/dist-packages as root (`cmake --install --component python`: the
# module and its .pyi stub, nothing else), else the user's site-packages (the same two files).
pymsg=""
if grep -q '^BLADEROW_BUILD_PYTHON:BOOL=ON' "$build/CMakeCache.txt"; then
  cmake --build "$build" -j"$jobs" --target bladerow_python >/dev/null
  if [ "$(id -u)" -eq 0 ]; then
    cmake --install "$build" --component python --prefix /usr/local >/dev/null
    pydir=/usr/local/$(sed -n 's/^BLADEROW_PYTHON_INSTALL_DIR:STRING=//p' "$build/CMakeCache.txt")
  else
    pydir=$(/usr/bin/python3 -m site --user-site)
    mkdir -p "$pydir"
    cp "$build"/python/bladerow.cpython-*.so "$build/python/bladerow.pyi" "$pydir/"
  fi
  pymsg="Python module: import bladerow ($(/usr/bin/python3 -c 'import bladerow; print(bladerow.__version__)'), installed in $pydir)"
fi

# Headline numbers (the tables hold the rest).
echo
echo "Flutter speed V_F/(b omega0), fig. 6 (torsion only, alternating mistuning level):"
for v in undamped damped; do
  printf '  %-9s' "$v"
  tail -n +2 "$out/fig06/$v/flutter.csv" | awk -F, '{printf " %s%%:%.3f", $2*100, $5}'
  echo
done
echo "Largest peak torsional response vs the tuned peak, fig. 13 (1 % alternating):"
for v in undamped damped; do
  awk -F, -v v="$v" '$3=="torsion" {a[$1","$2]=$6} END {
      printf "  %-9s R = 11: %+.0f %%   R = 39: %+.0f %%\n", v,
        100*(a["11,mistuned"]/a["11,tuned"]-1), 100*(a["39,mistuned"]/a["39,tuned"]-1) }' \
    "$out/fig13/$v/response_peaks.csv"
done
echo
echo "Rotor 12 results in $out/ (one folder per case), figures in $out/figures/:"
ls -1 "$out/figures"
[ -z "$pymsg" ] || { echo; echo "$pymsg"; }
