#!/usr/bin/env bash
# Builds and runs the exactness benchmark; writes benchmark/RESULTS-exactness.md and the figure
# doc/figures/float-failure.svg (the first float set that claims a contact it cannot free).
#   bash benchmark/run_exactness.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmark/common.sh
build_target exactness_benchmark
out=benchmark/RESULTS-exactness.md
start=$(date +%s)
{
  results_header "Exactness benchmark: the paper's floating-point lower bound against the exact one" "bash benchmark/run_exactness.sh"
  build/bin/exactness_benchmark examples/data --figure doc/figures/float-failure.svg
} | tee "$out"
echo >> "$out"
echo "Wall time of the whole run: $(( $(date +%s) - start )) s." | tee -a "$out"
