#!/usr/bin/env bash
# Issue 14's study benchmarks through the tool, one process against two MPI ranks, on the case
# files of this folder (N = 56 coupled Rotor 12): 10^4 forced responses, 10^4 least-stable
# modes, 10^3 flutter speeds. Each case runs once on 1 process and once under
# `mpirun -np 2`; the script prints both wall times, their ratio, and checks that the two
# samples.csv are identical. Run it on an otherwise idle machine (the figures are wall times).
#   bash bench/statistics_mpi/run.sh [BUILD_DIR]   (default build/; needs an MPI build)
# SAMPLES=N overrides every case's sample count (a quicker run; times scale linearly).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
tool=$build/apps/bladerow
[ -x "$tool" ] || { echo "run.sh: no $tool (build the tool first)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "run.sh: mpirun not found (openmpi-bin)" >&2; exit 2; }
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for case in response_10000 least_stable_10000 flutter_1000; do
  src=$here/$case.toml
  if [ -n "${SAMPLES:-}" ]; then
    sed "s/^samples = .*/samples = $SAMPLES/" "$src" > "$work/$case.toml"
    src=$work/$case.toml
  fi
  t0=$(date +%s.%N)
  "$tool" run "$src" -o "$work/$case.1" -q
  t1=$(date +%s.%N)
  mpirun --oversubscribe -np 2 "$tool" run "$src" -o "$work/$case.2" -q
  t2=$(date +%s.%N)
  cmp -s "$work/$case.1/samples.csv" "$work/$case.2/samples.csv" || { echo "$case: samples differ" >&2; exit 1; }
  awk -v c="$case" -v a="$t0" -v b="$t1" -v d="$t2" \
    'BEGIN { printf "%-20s 1 process %8.1f s   2 ranks %8.1f s   ratio %.2f   (samples.csv identical)\n", c, b - a, d - b, (b - a) / (d - b) }'
done
