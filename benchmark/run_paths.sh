#!/usr/bin/env bash
# Path peeling (`divsep upper-bound --grouping paths`, also with --bands-beside-peels) against the
# default grouping (`best`) and directional peeling alone (`peel`): pieces, moves, wall seconds
# (verification included), peak memory; writes benchmark/RESULTS-paths.md.
#   bash benchmark/run_paths.sh [LIMIT] [SHAPES...]
# LIMIT: --time-limit of each run in seconds (default 300; a run stopped by it: exit 4).
# SHAPES: WKT files (default: the bundled paper shapes, the leaves 3..8 and the real outlines).
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-300}
shift || true
shapes=("$@")
source benchmark/common.sh
build_target divsep_cli
work=$(mktemp -d)
if ((${#shapes[@]} == 0)); then
  shapes=(examples/data/cavity.wkt examples/data/spiral.wkt examples/data/dumbbell.wkt examples/data/four_notch.wkt examples/data/mammoth.wkt)
  for n in 3 4 5 6 7 8; do
    build/bin/divsep generate leaves "$n" -o "$work/leaves$n.wkt" > /dev/null
    shapes+=("$work/leaves$n.wkt")
  done
  shapes+=(examples/data/real/*.wkt test/data/shapes/chamber_slot.wkt)
fi
out=benchmark/RESULTS-paths.md
{
  results_header "Path peeling against the other groupings" "bash benchmark/run_paths.sh $limit $*"
  echo "Each cell: \`/usr/bin/time divsep upper-bound SHAPE.wkt --grouping G --time-limit $limit\`: pieces / moves,"
  echo "wall seconds (verification included), peak MiB; \"exit 4\": the limit stopped the run, \"exit 1\": no plan."
  echo "Pieces are connected regions; every plan printed was verified exactly. paths: the plan \`--grouping paths\`"
  echo "keeps (its paths plan or the peel plan it makes too, the fewer pieces); paths --bands-beside-peels: the same"
  echo "with that option (the manual, \"Path peeling\")."
  echo
  echo "| shape | best | peel | paths | paths --bands-beside-peels | paths: pieces per stage |"
  echo "|---|---|---|---|---|---|"
  for shape in "${shapes[@]}"; do
    label=${shape#examples/data/}
    [[ $label == /* ]] && label=$(basename "$label")
    row="| ${label%.wkt} |"
    stages=""
    for g in best peel paths paths+bands; do
      extra=()
      [ "$g" = paths+bands ] && extra=(--bands-beside-peels)
      set +e
      /usr/bin/time -f "%e %M" -o "$work/t" build/bin/divsep upper-bound "$shape" --grouping "${g%+bands}" "${extra[@]}" --time-limit "$limit" > "$work/o" 2> "$work/e"
      code=$?
      set -e
      read -r wall kib < <(tail -1 "$work/t")
      if [ "$code" = 0 ]; then
        pm=$(sed -n 's/^upper bound: \([0-9]*\) pieces, \([0-9]*\) moves$/\1 \/ \2/p' "$work/o")
        row="$row $pm, $wall s, $((kib / 1024)) MiB |"
        [ "$g" = paths ] && stages=$(grep '^pieces per stage:' "$work/o" | grep -oE '(stage: peeling|path peeling|cell escapes|grouped cells|grid components) [0-9]+' | sed 's/stage: //' | paste -sd, - | sed 's/,/, /g')
      else
        row="$row exit $code, $wall s |"
      fi
    done
    echo "$row $stages |"
  done
} > "$out"
cat "$out"
