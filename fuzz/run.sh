#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ for SECONDS each over its seed corpus (fuzz/corpus/<target>,
# read only: new inputs go to a scratch folder). Exit status 1 if any target found a crash, a
# leak, a timeout or a sanitizer report (the reproducer is left in the current folder).
#   bash fuzz/run.sh BUILD_DIR [SECONDS] [extra libFuzzer flags...]
set -euo pipefail
build=$1
seconds=${2:-20}
shift $(( $# >= 2 ? 2 : 1 ))
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
for target in fuzz_case_reader fuzz_blade_csv fuzz_aero_args; do
  mkdir -p "$scratch/$target"
  dict=()
  [ "$target" = fuzz_case_reader ] && dict=(-dict="$here/case.dict")
  # -rss_limit_mb: the tool must stay far below 2 GB on any input; -timeout: one input, seconds.
  if ! "$build/$target" "$scratch/$target" "$here/corpus/$target" "${dict[@]}" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
      "$@" 2> "$scratch/$target.log"; then
    status=1
    tail -40 "$scratch/$target.log"
  fi
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)|cov: ' "$scratch/$target.log" |
    tail -3 | sed "s/^/$target: /"
done
exit $status
