#!/usr/bin/env bash
# The lower bound on outlines at full resolution (examples/data/real-hires: 1,853-2,839 vertices):
# `divsep lower-bound` as a user runs it, wall clock from start to exit (certificate check
# included) and peak memory from /usr/bin/time; writes benchmark/RESULTS-full-resolution.md.
#   bash benchmark/run_full_resolution.sh [TIME_LIMIT] [WKT...]   (default 120 s; the three outlines)
# DIVSEP=path/to/divsep runs that binary instead of building build/bin/divsep.
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-120}
shift || true
files=("$@")
((${#files[@]})) || files=(examples/data/real-hires/*.wkt)
source benchmark/common.sh
DIVSEP_SET=${DIVSEP:-}
if [ -z "${DIVSEP:-}" ]; then
  build_target divsep_cli
  DIVSEP=build/bin/divsep
fi
out=benchmark/RESULTS-full-resolution.md
work=$(mktemp -d)
{
  results_header "Lower bound at full resolution" "${DIVSEP_SET:+DIVSEP=$DIVSEP }bash benchmark/run_full_resolution.sh $limit ${files[*]}"
  echo "Each row: \`/usr/bin/time divsep lower-bound FILE --time-limit $limit --quiet\` (strong model, K = 3, exact"
  echo "cover, the certificate check of the default \`--check auto\`). 'core': the contacts the bound rests on and the"
  echo "distinct maximal sets on them (families this large are solved on a core of contacts); 'checked on': the"
  echo "contacts on which every maximal set's membership was re-checked exactly. Seconds per phase from the"
  echo "output's seconds line; wall and peak memory from /usr/bin/time."
  echo
  echo "| outline | vertices | contacts | maximal sets | core contacts / sets | lower bound | cover | proven minimum | candidates s | cover s | wall s | peak MiB | exit | checked on |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for f in "${files[@]}"; do
    name=$(basename "$f" .wkt)
    vertices=$(grep -o ',' "$f" | wc -l)
    set +e
    /usr/bin/time -f "%e %M" -o "$work/time" "$DIVSEP" lower-bound "$f" --time-limit "$limit" --quiet > "$work/out" 2> "$work/err"
    code=$?
    set -e
    read -r wall kib < <(tail -1 "$work/time")
    if [ "$code" = 0 ]; then
      contacts=$(sed -n 's/^contact points: \([0-9]*\),.*/\1/p' "$work/out")
      sets=$(sed -n 's/.*maximal sets: \([0-9]*\)$/\1/p' "$work/out")
      core=$(sed -n 's/^\(core\|reduced\): \([0-9]*\) contacts[^,]*, \([0-9]*\) sets.*/\2 \/ \3/p' "$work/out")
      bound=$(sed -n 's/^lower bound: \([0-9]*\) .*/\1/p' "$work/out")
      proven=$(grep -q '^lower bound: [0-9]* (exact minimum cover' "$work/out" && echo yes || echo no)
      cover=$(sed -n 's/.*(greedy cover \([0-9]*\)).*/\1/p' "$work/out")
      best=$(grep -c '^  set [0-9]*:' "$work/out" || true)
      more=$(sed -n 's/^  \.\.\. and \([0-9]*\) more sets.*/\1/p' "$work/out")
      best=$((best + ${more:-0}))
      cand=$(sed -n 's/^seconds: .*candidates \([0-9.e+-]*\),.*/\1/p' "$work/out")
      cov=$(sed -n 's/^seconds: .*, cover \([0-9.e+-]*\) .*/\1/p' "$work/out")
      checked=$(grep '^certificate:' "$work/out" | sed 's/^certificate: //; s/ (of.*//; s/;.*//')
      echo "| $name | $vertices | $contacts | $sets | ${core:--} | $bound | $best (greedy $cover) | $proven | $cand | $cov | $wall | $((kib / 1024)) | $code | $checked |"
    else
      what="$(grep -v '^divsep: computing' "$work/err" | tail -1)"
      echo "| $name | $vertices | - | - | - | - | - | - | - | - | $wall | $((kib / 1024)) | $code | ${what//|/\\|} |"
    fi
  done
} | tee "$out"
rm -rf "$work"
