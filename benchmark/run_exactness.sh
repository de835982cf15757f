#!/usr/bin/env bash
# Builds and runs the exactness benchmark; writes benchmark/RESULTS-exactness.md and the figures
# doc/figures/float-failure.svg (the first float set that claims a contact it cannot free) and
# doc/figures/float-too-high.svg (the first "concurrent slits" input on which float_pairwise is too high).
# Then runs the same binary on the same inputs a second time and appends the rows that differ
# between the two runs, timings aside.
#   bash benchmark/run_exactness.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmark/common.sh
build_target exactness_benchmark
out=benchmark/RESULTS-exactness.md
start=$(date +%s)
{
  results_header "Exactness benchmark: the paper's floating-point lower bound against the exact one" "bash benchmark/run_exactness.sh"
  build/bin/exactness_benchmark examples/data --figure doc/figures/float-failure.svg --concurrency-figure doc/figures/float-too-high.svg
} | tee "$out"
echo >> "$out"
echo "Wall time of the whole run: $(( $(date +%s) - start )) s." | tee -a "$out"

# the rerun: table rows with every number that has a decimal point (the seconds) blanked
second=$(mktemp)
trap 'rm -f "$second" "$second".a "$second".b' EXIT
build/bin/exactness_benchmark examples/data > "$second"
normalise() { grep '^| ' "$1" | sed -E 's/\| [0-9]+\.[0-9]+ /| s /g; s/\| [0-9]+\.[0-9]+ /| s /g'; }
normalise "$out" > "$second".a
normalise "$second" > "$second".b
{
  echo
  echo "## Rerun"
  echo
  echo "The same binary on the same inputs, run again right after (seconds aside):"
  if diff -q "$second".a "$second".b > /dev/null; then
    echo "every row of every table is identical."
  else
    echo "the rows that differ (first run, then second run):"
    echo
    echo '```'
    diff "$second".a "$second".b | grep '^[<>]' || true
    echo '```'
  fi
} | tee -a "$out"
