#!/usr/bin/env bash
# The lower bound on outlines at full resolution (examples/data/real-hires: 1,853-2,839 vertices):
# `divsep lower-bound` as a user runs it (above 3000 contacts it grows a subset unasked), wall
# clock from start to exit (certificate check included) and peak memory from /usr/bin/time;
# writes benchmark/RESULTS-full-resolution.md. Then the same with `--all-contacts` (the complete
# family at once), with `--max-contacts M` for each M of SUBSETS (default "300 1000 3000"; empty:
# none), and with `--grow-contacts` (unless NO_GROW is set).
#   bash benchmark/run_full_resolution.sh [TIME_LIMIT] [WKT...]   (default 120 s; the three outlines)
# DIVSEP=path/to/divsep runs that binary instead of building build/bin/divsep.
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-120}
shift || true
files=("$@")
((${#files[@]})) || files=(examples/data/real-hires/*.wkt)
subsets=${SUBSETS-300 1000 3000}
source benchmark/common.sh
DIVSEP_SET=${DIVSEP:-}
if [ -z "${DIVSEP:-}" ]; then
  build_target divsep_cli
  DIVSEP=build/bin/divsep
fi
out=benchmark/RESULTS-full-resolution.md
work=$(mktemp -d)
# one row: `row FILE USED [divsep options...]`
row() {
  local f=$1 used=$2
  shift 2
  local name vertices code wall kib
  name=$(basename "$f" .wkt)
  vertices=$(grep -o ',' "$f" | wc -l)
  set +e
  /usr/bin/time -f "%e %M" -o "$work/time" "$DIVSEP" lower-bound "$f" --time-limit "$limit" --quiet "$@" > "$work/out" 2> "$work/err"
  code=$?
  set -e
  read -r wall kib < <(tail -1 "$work/time")
  if [ "$code" = 0 ]; then
    local contacts sampled sets core bound proven cover best more cand cov checked
    contacts=$(sed -n 's/^contact points: \([0-9]*\),.*/\1/p' "$work/out")
    sampled=$(sed -n 's/^contact subset: [0-9]* of the \([0-9]*\) sampled.*/\1/p' "$work/out")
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
    local rounds
    rounds=$(sed -n 's/^contact subset: .*, \([0-9]*\) rounds\{0,1\} (\(--grow-contacts\|grown unasked\).*/\1/p' "$work/out")
    [ -n "$rounds" ] && used="$used, $rounds rounds"
    grep -q "so the bound is the minimum cover of them all" "$work/out" && used="$used, frees all"
    echo "| $name | $vertices | $used | ${contacts}${sampled:+ of $sampled} | $sets | ${core:--} | $bound | $best (greedy $cover) | $proven | $cand | $cov | $wall | $((kib / 1024)) | $code | $checked |"
  else
    local what
    what="$(grep -v '^divsep: computing' "$work/err" | tail -1)"
    echo "| $name | $vertices | $used | - | - | - | - | - | - | - | - | $wall | $((kib / 1024)) | $code | ${what//|/\\|} |"
  fi
}
{
  results_header "Lower bound at full resolution" "${DIVSEP_SET:+DIVSEP=$DIVSEP }${SUBSETS+SUBSETS=\"$SUBSETS\" }bash benchmark/run_full_resolution.sh $limit ${files[*]}"
  echo "Each row: \`/usr/bin/time divsep lower-bound FILE --time-limit $limit --quiet [OPTION]\` (strong model,"
  echo "K = 3, exact cover, the certificate check of the default \`--check auto\`). 'used': 'default', no option (above"
  echo "3000 sampled contacts a subset grown unasked, as \`--grow-contacts\`); 'all': \`--all-contacts\`, every sampled contact"
  echo "at once; M: \`--max-contacts M\`, M contacts evenly spaced along A (a valid bound for the whole outline, never above"
  echo "that of all the contacts); 'grown': \`--grow-contacts\`, from 1000 contacts grown until the cover's motions free every sampled contact"
  echo "(the bound is then the minimum cover of all of them; 'contacts' and 'maximal sets' count those of the last round,"
  echo "'candidates s' and 'cover s' are summed over the rounds). 'core': the contacts the bound rests on and the distinct"
  echo "maximal sets on them (families this large are solved on a core of contacts; or the contacts and sets the reduction"
  echo "left); 'checked on': the contacts on which every maximal set's membership was re-checked"
  echo "exactly. Seconds per phase from the output's seconds line; wall and peak memory from /usr/bin/time."
  echo
  echo "| outline | vertices | used | contacts | maximal sets | core contacts / sets | lower bound | cover | proven minimum | candidates s | cover s | wall s | peak MiB | exit | checked on |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for f in "${files[@]}"; do
    row "$f" default
  done
  for f in "${files[@]}"; do
    row "$f" all --all-contacts
  done
  for m in $subsets; do
    for f in "${files[@]}"; do
      row "$f" "$m" --max-contacts "$m"
    done
  done
  if [ -z "${NO_GROW:-}" ]; then
    for f in "${files[@]}"; do
      row "$f" grown --grow-contacts
    done
  fi
} | tee "$out"
rm -rf "$work"
