#!/usr/bin/env bash
# The upper bound at full resolution: `divsep upper-bound` (default --grouping best) on the outlines
# of examples/data/real-hires (1,853-2,839 vertices), with the default --path-seconds (or those given);
# wall time, peak memory, pieces, the seconds of each stage; writes benchmark/RESULTS-upper-bound-hires.md.
#   bash benchmark/run_upper_bound_hires.sh [PATH_SECONDS...] (default: 5, the default of --path-seconds)
set -euo pipefail
cd "$(dirname "$0")/.."
stage_seconds=("$@")
((${#stage_seconds[@]})) || stage_seconds=(5)
source benchmark/common.sh
build_target divsep_cli
out=benchmark/RESULTS-upper-bound-hires.md
work=$(mktemp -d)
{
  results_header "Upper bound at full resolution" "bash benchmark/run_upper_bound_hires.sh ${stage_seconds[*]}"
  echo "Each row: \`/usr/bin/time divsep upper-bound FILE --path-seconds S --time-limit 600\` (grouping best: every"
  echo "plan is verified exactly before it is printed). exit 1: no plan (the grid for what the stages leave is too"
  echo "fine); 'stopped': a stage ended at --path-seconds, so the plan depends on the machine's speed. simplified: the"
  echo "vertices of the outer simplification of A the plan was made among (default --simplify-above 400 --simplify 0.001;"
  echo "the slivers between it and A carried along, sent after their neighbours or planned on their own; the manual,"
  echo "\"Outlines of many vertices\")."
  echo
  echo "| outline | vertices | simplified | --path-seconds | pieces | moves | kept | wall s | peak MiB | exit | stage seconds |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  for f in examples/data/real-hires/*.wkt; do
    name=$(basename "$f" .wkt)
    vertices=$(grep -o ',' "$f" | wc -l)
    for s in "${stage_seconds[@]}"; do
      set +e
      /usr/bin/time -f "%e %M" -o "$work/time" build/bin/divsep upper-bound "$f" --path-seconds "$s" --time-limit 600 > "$work/out" 2> "$work/err"
      code=$?
      set -e
      read -r wall kib < <(tail -1 "$work/time")
      if [ "$code" = 0 ]; then
        pieces=$(grep '^upper bound:' "$work/out" | grep -oE '[0-9]+ pieces' | cut -d' ' -f1)
        moves=$(grep '^upper bound:' "$work/out" | grep -oE '[0-9]+ moves' | cut -d' ' -f1)
        simplified=$(grep '^simplified A:' "$work/out" | grep -oE -- '-> [0-9]+' | cut -d' ' -f2 || true)
        kept=$(grep '^grouping:' "$work/out" | sed 's/^grouping: //; s/ (.*//')
        grep -q 'ended at --path-seconds' "$work/out" && kept="$kept, stopped"
        seconds=$(grep '^seconds:' "$work/out" | sed 's/^seconds: //; s/ grouping 0,//; s/ decomposition 0,//; s/ transit squares 0,//; s/ grid 0,//; s/ components 0,//; s/ plan 0,//')
      else
        pieces=-; moves=-; kept=-; simplified=-
        seconds=$(tail -1 "$work/err" | sed 's/^divsep: //')
      fi
      echo "| $name | $vertices | ${simplified:--} | $s | $pieces | $moves | $kept | $wall | $((kib / 1024)) | $code | $seconds |"
    done
  done
} > "$out"
rm -rf "$work"
echo "wrote $out"
