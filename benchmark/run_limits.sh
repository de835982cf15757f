#!/usr/bin/env bash
# The command line's limits: wall time of `divsep lower-bound` on large random stars, and of
# `divsep upper-bound` on real outlines, against --time-limit (from start to exit, certificate
# check or verification included), peak memory, and what was proved; writes
# benchmark/RESULTS-limits.md.
#   bash benchmark/run_limits.sh [LIMITS] [EDGES...]   (LIMITS: seconds, comma-separated; default 30,120; EDGES: 2048 4096)
# The upper-bound rows take the outlines in UPPER_SHAPES (default: the snail at 120 vertices and
# at full resolution).
set -euo pipefail
cd "$(dirname "$0")/.."
limits=${1:-30,120}
shift || true
sizes=("$@")
((${#sizes[@]})) || sizes=(2048 4096)
source benchmark/common.sh
build_target lower_bound_benchmark
build_target divsep_cli
out=benchmark/RESULTS-limits.md
work=$(mktemp -d)
{
  results_header "Limits: divsep lower-bound (random stars) and upper-bound (real outlines) against --time-limit" "bash benchmark/run_limits.sh $limits ${sizes[*]}"
  echo "Each row: \`lower_bound_benchmark star N 1\` (a random star-shaped polygon with N edges in ice, seed 1), then"
  echo "\`/usr/bin/time divsep lower-bound STAR.wkt --time-limit S --json F\`. Wall and peak memory from /usr/bin/time;"
  echo "exit 0: a bound proven and printed (its certificate checked completely or on the contacts it rests on),"
  echo "exit 4: the limit stopped the run before anything was proven."
  echo
  echo "| edges | time limit s | wall s | peak MiB | exit | what was printed |"
  echo "|---|---|---|---|---|---|"
  for n in "${sizes[@]}"; do
    build/bin/lower_bound_benchmark star "$n" 1 > "$work/star$n.wkt"
  done
  for limit in ${limits//,/ }; do
  for n in "${sizes[@]}"; do
    set +e
    /usr/bin/time -f "%e %M" -o "$work/time$n" build/bin/divsep lower-bound "$work/star$n.wkt" --time-limit "$limit" --json "$work/lb$n.json" > "$work/out$n" 2> "$work/err$n"
    code=$?
    set -e
    read -r wall kib < <(tail -1 "$work/time$n")
    if [ "$code" = 0 ]; then
      what="$(grep '^lower bound:' "$work/out$n"); $(grep '^certificate:' "$work/out$n" | cut -c1-100); $(grep '^seconds:' "$work/out$n")"
    else
      what="$(grep -v '^divsep: computing' "$work/err$n" | tail -1)"
    fi
    echo "| $n | $limit | $wall | $((kib / 1024)) | $code | ${what//|/\\|} |"
  done
  done
  echo
  echo "Upper bound: \`/usr/bin/time divsep upper-bound SHAPE.wkt --time-limit S\` (default grouping \`best\`). Exit 0: a plan"
  echo "made and verified in time; 4: the limit stopped the run before a plan was verified; 1: no plan (the grid too fine)."
  echo
  echo "| shape | time limit s | wall s | peak MiB | exit | what was printed |"
  echo "|---|---|---|---|---|---|"
  for limit in ${limits//,/ }; do
  for shape in ${UPPER_SHAPES:-examples/data/real/snail.wkt examples/data/real-hires/snail.wkt}; do
    set +e
    /usr/bin/time -f "%e %M" -o "$work/utime" build/bin/divsep upper-bound "$shape" --time-limit "$limit" > "$work/uout" 2> "$work/uerr"
    code=$?
    set -e
    read -r wall kib < <(tail -1 "$work/utime")
    if [ "$code" = 0 ]; then
      what="$(grep '^upper bound:' "$work/uout"); $(grep '^grouping:' "$work/uout"); $(grep '^verified:' "$work/uout")"
    else
      what="$(grep -v '^divsep: planning' "$work/uerr" | tail -1)"
    fi
    echo "| ${shape#examples/data/} | $limit | $wall | $((kib / 1024)) | $code | ${what//|/\\|} |"
  done
  done
} | tee "$out"
rm -rf "$work"
